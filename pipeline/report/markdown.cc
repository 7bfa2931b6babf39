#include "pipeline/report/markdown.h"

#include "pipeline/common/one_line.h"

namespace smc::report {
namespace {
// A cell is one line without addresses (solver messages can span lines); the full text
// belongs in result.json.
std::string CellLine(const std::string& s) { return AsOneLine(s); }
std::string CsvCell(const std::string& cell) {
  const std::string s = CellLine(cell);
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}
}  // namespace

std::string Table::Markdown() const {
  std::string out = "|";
  for (const auto& h : header_) out += " " + h + " |";
  out += "\n|";
  for (size_t i = 0; i < header_.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : rows_) {
    out += "|";
    for (const auto& c : r) out += " " + CellLine(c) + " |";
    out += "\n";
  }
  return out;
}

std::string Table::Csv() const {
  std::string out;
  for (size_t i = 0; i < header_.size(); ++i) out += (i ? "," : "") + CsvCell(header_[i]);
  out += "\n";
  for (const auto& r : rows_) {
    for (size_t i = 0; i < r.size(); ++i) out += (i ? "," : "") + CsvCell(r[i]);
    out += "\n";
  }
  return out;
}

}  // namespace smc::report
