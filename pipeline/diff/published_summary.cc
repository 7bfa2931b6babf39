#include "pipeline/diff/published_summary.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <cctype>

#include "pipeline/diff/cells.h"
#include "pipeline/diff/tree_io.h"

namespace fs = std::filesystem;

namespace smc::diff {

namespace {

bool IsVerdictColumn(const std::string& header) { return header == "flag" || header.rfind("verdict", 0) == 0; }

// The reports' convention: a cell outside tolerance is flagged with a word in capitals
// ("EXCEEDS", "MISPRINT", "DIFFERS (sign)"); "ok; PARTS from ...", "agrees", "self-check"
// and "not checked" are not outside.
bool Flagged(const std::string& verdict) {
  size_t n = 0;
  while (n < verdict.size() && std::isupper(static_cast<unsigned char>(verdict[n]))) ++n;
  return n >= 3 && (n == verdict.size() || !std::isalpha(static_cast<unsigned char>(verdict[n])));
}

std::string Clip(const std::string& s) { return s.size() <= 80 ? s : s.substr(0, 77) + "..."; }

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(' ');
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(' ') - a + 1);
}

// The flagged rows of one table given as header + rows of fields.
void FlagRows(const std::string& where, const std::vector<std::string>& header,
              const std::vector<std::pair<int, std::vector<std::string>>>& rows, std::vector<std::string>* out) {
  std::vector<size_t> verdicts;
  for (size_t c = 0; c < header.size(); ++c)
    if (IsVerdictColumn(header[c])) verdicts.push_back(c);
  for (const auto& [line, fields] : rows) {
    bool flagged = false;
    for (size_t c : verdicts) flagged |= c < fields.size() && Flagged(fields[c]);
    if (!flagged) continue;
    std::string text = where + " line " + std::to_string(line) + ":";
    for (size_t c = 0; c < fields.size(); ++c)
      text += (c ? ", " : " ") + (c < header.size() ? header[c] : "?") + "=" + Clip(fields[c]);
    out->push_back(text);
  }
}

void FlagCsv(const std::string& text, std::vector<std::string>* out) {
  const std::vector<Row> rows = CsvRows("table.csv", text);
  if (rows.empty()) return;
  std::vector<std::pair<int, std::vector<std::string>>> body;
  for (size_t i = 1; i < rows.size(); ++i) body.emplace_back(rows[i].line, rows[i].fields);
  FlagRows("table.csv", rows[0].fields, body, out);
}

std::vector<std::string> MarkdownCells(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = 1;
  for (size_t bar = line.find('|', start); bar != std::string::npos; bar = line.find('|', start)) {
    cells.push_back(Trim(line.substr(start, bar - start)));
    start = bar + 1;
  }
  return cells;
}

// Every markdown table of table.md: a header line, a |---| line, rows.
void FlagMarkdown(const std::string& text, std::vector<std::string>* out) {
  const std::vector<Row> lines = TextRows(text);
  for (size_t i = 0; i + 1 < lines.size(); ++i) {
    if (lines[i].display.rfind("|", 0) != 0 || lines[i + 1].display.rfind("|---", 0) != 0) continue;
    const auto header = MarkdownCells(lines[i].display);
    std::vector<std::pair<int, std::vector<std::string>>> body;
    size_t j = i + 2;
    for (; j < lines.size() && lines[j].display.rfind("|", 0) == 0; ++j)
      body.emplace_back(lines[j].line, MarkdownCells(lines[j].display));
    FlagRows("table.md", header, body, out);
    i = j;
  }
}

int IntOr0(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number_integer() ? j[key].get<int>() : 0;
}

}  // namespace

std::vector<PublishedTable> SummarisePublished(const std::string& dir) {
  std::vector<PublishedTable> tables;
  for (const auto& file : ListFiles(dir)) {
    const fs::path p(file);
    if (p.filename() != "result.json" || p.parent_path().empty() || p.parent_path().has_parent_path()) continue;
    PublishedTable t;
    t.name = p.parent_path().string();
    const nlohmann::json j = ParseJson(fs::path(dir) / file);
    if (j.contains("summary") && j["summary"].is_object()) {
      const auto& s = j["summary"];
      t.cells_compared = IntOr0(s, "cells_compared");
      t.cells_outside = IntOr0(s, "cells_outside_tolerance");
      if (s.contains("text") && s["text"].is_string()) t.summary = s["text"].get<std::string>();
    }
    const fs::path folder = fs::path(dir) / t.name;
    if (fs::is_regular_file(folder / "table.csv")) FlagCsv(ReadFile(folder / "table.csv"), &t.flagged_rows);
    else if (fs::is_regular_file(folder / "table.md")) FlagMarkdown(ReadFile(folder / "table.md"), &t.flagged_rows);
    tables.push_back(t);
  }
  return tables;
}

std::string FormatPublished(const std::vector<PublishedTable>& tables, const std::vector<PublishedTable>& old_tables) {
  std::map<std::string, const PublishedTable*> old;
  for (const auto& t : old_tables) old[t.name] = &t;
  std::string out;
  int compared = 0, outside = 0;
  for (const auto& t : tables) {
    compared += t.cells_compared;
    outside += t.cells_outside;
    out += t.name + ": " + std::to_string(t.cells_outside) + " of " + std::to_string(t.cells_compared) +
           " published cells outside tolerance";
    if (!old_tables.empty()) {
      const auto it = old.find(t.name);
      out += it == old.end() ? " (new report)"
                             : " (was " + std::to_string(it->second->cells_outside) + " of " +
                                   std::to_string(it->second->cells_compared) + ")";
    }
    out += "\n";
    if (!t.summary.empty()) out += "  " + t.summary + "\n";
    for (const auto& r : t.flagged_rows) out += "  " + r + "\n";
  }
  for (const auto& t : old_tables)

    if (!std::any_of(tables.begin(), tables.end(), [&](const PublishedTable& n) { return n.name == t.name; }))
      out += t.name + ": removed report (was " + std::to_string(t.cells_outside) + " of " +
             std::to_string(t.cells_compared) + ")\n";
  out += "total: " + std::to_string(outside) + " of " + std::to_string(compared) + " published cells outside tolerance\n";
  return out;
}

}  // namespace smc::diff
