#include "pipeline/diff/report_diff.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "pipeline/common/input_error.h"
#include "pipeline/diff/cells.h"
#include "pipeline/diff/tolerance.h"
#include "pipeline/diff/tree_io.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace smc::diff {

namespace {

// Keys whose values say where and when a report was made, or how it was executed (the
// workers, the members computed in this process, the speed), not what it found.
bool IsProvenanceKey(const std::string& key) {
  static const std::set<std::string> keys = {"provenance", "git_revision", "host",          "started_utc",
                                             "libraries",  "wall_time_s",  "process_time_s", "execution"};
  return keys.count(key) > 0;
}

// What a report folder's result.json says about the whole folder: its scenario kind and the
// provenance strings to mask in its text files.
struct ReportInfo {
  std::string kind;
  std::vector<std::string> provenance_values;
};

// Every string under `j` (iteratively: a result.json may be deep).
void CollectProvenance(const json& root, std::vector<std::string>* out) {
  std::vector<const json*> todo = {&root};
  while (!todo.empty()) {
    const json* j = todo.back();
    todo.pop_back();
    if (j->is_object() || j->is_array()) {
      for (const auto& v : *j) todo.push_back(&v);
    } else if (j->is_string()) {
      out->push_back(j->get<std::string>());
    }
  }
}

// The strings under every provenance key of `j`, wherever it sits.
void CollectProvenanceValues(const json& root, std::vector<std::string>* out) {
  std::vector<const json*> todo = {&root};
  while (!todo.empty()) {
    const json* j = todo.back();
    todo.pop_back();
    if (!j->is_object()) continue;
    for (auto it = j->begin(); it != j->end(); ++it) {
      if (IsProvenanceKey(it.key())) CollectProvenance(it.value(), out);
      else todo.push_back(&it.value());
    }
  }
}

ReportInfo ReadReportInfo(const fs::path& tree, const std::string& file) {
  ReportInfo info;
  const auto slash = file.find('/');
  if (slash == std::string::npos) {
    info.kind = "index";
    return info;
  }
  const fs::path result = tree / file.substr(0, slash) / "result.json";
  if (!fs::is_regular_file(result)) return info;
  const json j = ParseJson(result);
  if (j.contains("scenario") && j["scenario"].is_object() && j["scenario"].contains("kind") &&
      j["scenario"]["kind"].is_string())
    info.kind = j["scenario"]["kind"].get<std::string>();
  CollectProvenanceValues(j, &info.provenance_values);
  std::sort(info.provenance_values.begin(), info.provenance_values.end(),
            [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  return info;
}

// The provenance values of both reports, each once, longest first (as MaskProvenance needs:
// a value inside a longer one is masked after it).
std::vector<std::string> BothSides(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> all(a);
  all.insert(all.end(), b.begin(), b.end());
  std::sort(all.begin(), all.end(), [](const std::string& x, const std::string& y) {
    return x.size() != y.size() ? x.size() > y.size() : x < y;
  });
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

// Replaces each whole-word occurrence of a provenance value by "<provenance>".
std::string MaskProvenance(std::string text, const std::vector<std::string>& values) {
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (const auto& v : values) {
    if (v.empty()) continue;
    for (size_t pos = text.find(v); pos != std::string::npos; pos = text.find(v, pos)) {
      const bool left = pos == 0 || !word(text[pos - 1]);
      const bool right = pos + v.size() >= text.size() || !word(text[pos + v.size()]);
      if (left && right) {
        text.replace(pos, v.size(), "<provenance>");
        pos += 12;
      } else {
        pos += v.size();
      }
    }
  }
  return text;
}

std::string Describe(const Tolerance& t) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: rel %g, abs %g", t.name.c_str(), t.relative, t.absolute);
  return buf;
}

std::string Shorten(const std::string& s) { return s.size() <= 160 ? s : s.substr(0, 157) + "..."; }

// The two texts cut down to where they differ, with the same context on both sides, so that
// a change inside a long line is visible: "...context[old part]context...".
std::pair<std::string, std::string> DifferingSpans(const std::string& a, const std::string& b) {
  if (a.size() <= 160 && b.size() <= 160) return {a, b};
  size_t pre = 0;
  while (pre < a.size() && pre < b.size() && a[pre] == b[pre]) ++pre;
  size_t suf = 0;
  while (suf < a.size() - pre && suf < b.size() - pre && a[a.size() - 1 - suf] == b[b.size() - 1 - suf]) ++suf;
  const size_t context = 30;
  const size_t from = pre > context ? pre - context : 0;
  auto cut = [&](const std::string& t) {
    const size_t end = std::min(t.size(), t.size() - suf + context);
    std::string middle = t.substr(from, end - from);
    if (middle.size() > 200) middle = middle.substr(0, 197) + "...";
    return (from > 0 ? "..." : "") + middle + (end < t.size() ? "..." : "");
  };
  return {cut(a), cut(b)};
}

// ---- result.json -------------------------------------------------------------------

// The leaves of `root` by their JSON paths, in document order, without the provenance;
// iterative, so a deep file cannot exhaust the stack.
void Flatten(const json& root, std::vector<std::pair<std::string, const json*>>* out) {
  struct Item {
    const json* j;
    std::string path;
  };
  std::vector<Item> todo = {{&root, ""}};
  while (!todo.empty()) {
    Item item = std::move(todo.back());
    todo.pop_back();
    const json& j = *item.j;
    if (j.is_object()) {
      std::vector<Item> children;
      for (auto it = j.begin(); it != j.end(); ++it)
        if (!IsProvenanceKey(it.key())) children.push_back({&it.value(), item.path + "/" + it.key()});
      todo.insert(todo.end(), std::make_move_iterator(children.rbegin()), std::make_move_iterator(children.rend()));
    } else if (j.is_array()) {
      for (size_t i = j.size(); i-- > 0;) todo.push_back({&j[i], item.path + "/" + std::to_string(i)});
    } else {
      out->emplace_back(std::move(item.path), &j);
    }
  }
}

std::string LastKey(const std::string& path, const std::string& fallback) {
  // The last path element that is a name, not an array index.
  size_t end = path.size();
  while (end > 0) {
    const size_t start = path.rfind('/', end - 1);
    const std::string part = path.substr(start + 1, end - start - 1);
    if (!part.empty() && !std::all_of(part.begin(), part.end(), ::isdigit)) return part;
    if (start == 0 || start == std::string::npos) break;
    end = start;
  }
  return fallback;
}

void DiffJson(const std::string& file, const json& a, const json& b, const std::string& kind, TreeDiff* d) {
  std::vector<std::pair<std::string, const json*>> fa, fb;
  Flatten(a, &fa);
  Flatten(b, &fb);
  std::map<std::string, const json*> mb(fb.begin(), fb.end());
  std::set<std::string> in_a;
  for (const auto& [path, va] : fa) {
    in_a.insert(path);
    const auto it = mb.find(path);
    if (it == mb.end()) {
      d->changes.push_back({file, path, va->dump(), "", "", Change::Type::kRemoved});
      continue;
    }
    const json* vb = it->second;
    ++d->cells_compared;
    if (va->is_number() && vb->is_number()) {
      // The resolved scenario is the input of the run: held to the strictest class.
      const bool input = path.rfind("/scenario/", 0) == 0;
      const Tolerance& t = input ? ToleranceNamed("closed_form") : ToleranceFor(kind, LastKey(path, ""));
      if (!Within(va->get<double>(), vb->get<double>(), t))
        d->changes.push_back({file, path, va->dump(), vb->dump(), Describe(t), Change::Type::kNumber});
    } else if (va->dump() != vb->dump()) {
      const auto [x, y] = DifferingSpans(va->dump(), vb->dump());
      d->changes.push_back({file, path, x, y, "", Change::Type::kText});
    }
  }
  for (const auto& [path, vb] : fb)
    if (!in_a.count(path)) d->changes.push_back({file, path, "", vb->dump(), "", Change::Type::kAdded});
}

// ---- rows of CSV and text files ----------------------------------------------------

// Pairs of row indices (-1 for "absent on that side") in file order, matching equal
// skeletons by a longest common subsequence.
std::vector<std::pair<int, int>> Align(const std::vector<Row>& a, const std::vector<Row>& b) {
  const int n = int(a.size()), m = int(b.size());
  int lo = 0;
  while (lo < n && lo < m && a[lo].skeleton == b[lo].skeleton) ++lo;
  int hi_a = n, hi_b = m;
  while (hi_a > lo && hi_b > lo && a[hi_a - 1].skeleton == b[hi_b - 1].skeleton) --hi_a, --hi_b;
  const int na = hi_a - lo, nb = hi_b - lo;
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < lo; ++k) pairs.emplace_back(k, k);
  if (double(na) * double(nb) > 4e6) {  // too large to align: the middle is removed, then added
    for (int i = 0; i < na; ++i) pairs.emplace_back(lo + i, -1);
    for (int j = 0; j < nb; ++j) pairs.emplace_back(-1, lo + j);
    for (int k = 0; k < n - hi_a; ++k) pairs.emplace_back(hi_a + k, hi_b + k);
    return pairs;
  }
  std::vector<std::vector<int>> lcs(size_t(na + 1), std::vector<int>(size_t(nb + 1), 0));
  for (int i = na - 1; i >= 0; --i)
    for (int j = nb - 1; j >= 0; --j)
      lcs[i][j] = a[lo + i].skeleton == b[lo + j].skeleton ? lcs[i + 1][j + 1] + 1
                                                            : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  int i = 0, j = 0;
  while (i < na || j < nb) {
    if (i < na && j < nb && a[lo + i].skeleton == b[lo + j].skeleton) pairs.emplace_back(lo + i++, lo + j++);
    else if (j < nb && (i == na || lcs[i][j + 1] >= lcs[i + 1][j])) pairs.emplace_back(-1, lo + j++);
    else pairs.emplace_back(lo + i++, -1);
  }
  for (int k = 0; k < n - hi_a; ++k) pairs.emplace_back(hi_a + k, hi_b + k);
  return pairs;
}


// A run of rows present on one side only: the first removed rows paired with the first added
// ones are changed rows (both versions shown where they differ), the rest removed or added.
void ReportUnmatched(const std::string& file, const std::vector<Row>& a, const std::vector<Row>& b,
                     const std::vector<int>& removed, const std::vector<int>& added, TreeDiff* d) {
  const size_t paired = std::min(removed.size(), added.size());
  for (size_t k = 0; k < paired; ++k) {
    const auto [x, y] = DifferingSpans(a[removed[k]].display, b[added[k]].display);
    d->changes.push_back({file, "line " + std::to_string(b[added[k]].line), x, y, "", Change::Type::kText});
  }
  for (size_t k = paired; k < removed.size(); ++k)
    d->changes.push_back({file, "line " + std::to_string(a[removed[k]].line), Shorten(a[removed[k]].display), "", "",
                          Change::Type::kRemoved});
  for (size_t k = paired; k < added.size(); ++k)
    d->changes.push_back({file, "line " + std::to_string(b[added[k]].line), "", Shorten(b[added[k]].display), "",
                          Change::Type::kAdded});
}

void DiffRows(const std::string& file, const std::vector<Row>& a, const std::vector<Row>& b, const std::string& kind,
              TreeDiff* d) {
  std::vector<int> removed, added;
  for (const auto& [i, j] : Align(a, b)) {
    if (j < 0 || i < 0) {
      (j < 0 ? removed : added).push_back(j < 0 ? i : j);
      continue;
    }
    ReportUnmatched(file, a, b, removed, added, d);
    removed.clear();
    added.clear();
    ++d->cells_compared;  // the row's text
    for (size_t k = 0; k < a[i].numbers.size(); ++k) {
      const NumberCell& x = a[i].numbers[k];
      const NumberCell& y = b[j].numbers[k];
      ++d->cells_compared;
      const Tolerance& t = ToleranceFor(kind, x.column);
      if (Within(x.value, y.value, t, std::max(x.printed_unit, y.printed_unit))) continue;
      std::string where = "line " + std::to_string(b[j].line);
      where += x.column.empty() ? ", number " + std::to_string(k + 1) : ", column " + x.column;
      where += " (in: " + Shorten(b[j].display) + ")";
      d->changes.push_back({file, where, x.text, y.text, Describe(t), Change::Type::kNumber});
    }
  }
  ReportUnmatched(file, a, b, removed, added, d);
}

// The files the diff reads as text (cell by cell); any other file is compared byte for byte,
// and a PNG by what its header says (the pixels depend on the rasteriser).
bool IsText(const std::string& ext) {
  static const std::set<std::string> text = {".json", ".csv", ".md", ".svg", ".dot", ".txt", ".jsonl"};
  return text.count(ext) > 0;
}

// "" when `bytes` is a PNG (signature and IHDR), else why not; *size receives its IHDR.
std::string PngHeader(const std::string& bytes, std::string* size) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.compare(0, 8, signature) != 0) return "not a PNG (no PNG signature)";
  if (bytes.size() < 33 || bytes.compare(12, 4, "IHDR") != 0) return "not a PNG (no IHDR header)";
  *size = bytes.substr(16, 13);  // width, height, depth, colour type, methods
  return "";
}

void DiffFile(const fs::path& old_dir, const fs::path& new_dir, const std::string& file, TreeDiff* d) {
  const std::string a = ReadFile(old_dir / file), b = ReadFile(new_dir / file);
  const std::string ext = fs::path(file).extension().string();
  const auto changed = [&](const std::string& why) {
    d->changes.push_back({file, "(whole file)", "<old bytes>", "<new bytes> (" + why + ")", "", Change::Type::kText});
  };
  if (ext == ".png") {
    if (a == b) return;
    std::string sa, sb;
    const std::string wa = PngHeader(a, &sa), wb = PngHeader(b, &sb);
    if (!wa.empty() || !wb.empty()) return changed("old: " + (wa.empty() ? "a PNG" : wa) + "; new: " + (wb.empty() ? "a PNG" : wb));
    if (sa != sb) return changed("a PNG of another size or format (IHDR differs)");
    return;  // the pixels depend on the rasteriser; the plotted numbers are in the CSV beside
  }
  if (!IsText(ext)) {
    ++d->cells_compared;
    if (a != b) changed("the bytes differ (a file the diff does not read as text is compared byte for byte)");
    return;
  }
  if (a.find('\0') != std::string::npos || b.find('\0') != std::string::npos) {
    ++d->cells_compared;
    if (a != b) changed("a NUL byte in a text file (" + std::string(a.find('\0') != std::string::npos ? "old" : "new") +
                        " side): not a report this tool wrote, or torn");
    return;
  }
  const ReportInfo ia = ReadReportInfo(old_dir, file), ib = ReadReportInfo(new_dir, file);
  const std::string kind = ib.kind.empty() ? ia.kind : ib.kind;
  // Both texts are masked with the provenance of both sides: a value that is one side's
  // revision (a committed study cited at the commit the old report was made at) is masked on
  // both, or it would read as a change on one. The result.json leaves still compare it exactly.
  const std::vector<std::string> masks = BothSides(ia.provenance_values, ib.provenance_values);
  if (ext == ".json") {
    DiffJson(file, ParseJson(old_dir / file), ParseJson(new_dir / file), kind, d);
  } else if (ext == ".csv") {
    DiffRows(file, CsvRows((old_dir / file).string(), MaskProvenance(a, masks)),
             CsvRows((new_dir / file).string(), MaskProvenance(b, masks)), kind, d);
  } else {
    DiffRows(file, TextRows(MaskProvenance(a, masks)), TextRows(MaskProvenance(b, masks)), kind, d);
  }
}

}  // namespace

TreeDiff DiffTrees(const std::string& old_dir, const std::string& new_dir) {
  const std::vector<std::string> a = ListFiles(old_dir), b = ListFiles(new_dir);
  TreeDiff d;
  std::vector<std::string> both;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  for (const auto& f : a)
    if (!std::binary_search(b.begin(), b.end(), f)) d.changes.push_back({f, "", "", "", "", Change::Type::kRemovedFile});
  for (const auto& f : b)
    if (!std::binary_search(a.begin(), a.end(), f)) d.changes.push_back({f, "", "", "", "", Change::Type::kAddedFile});
  for (const auto& f : both) {
    DiffFile(old_dir, new_dir, f, &d);
    ++d.files_compared;
  }
  return d;
}

std::string FormatDiff(const TreeDiff& d) {
  std::string out;
  int added = 0, removed = 0;
  for (const auto& c : d.changes) {
    switch (c.type) {
      case Change::Type::kAddedFile: out += "added file: " + c.file + "\n", ++added; break;
      case Change::Type::kRemovedFile: out += "removed file: " + c.file + "\n", ++removed; break;
      case Change::Type::kAdded: out += c.file + " " + c.where + ": added: " + c.new_text + "\n"; break;
      case Change::Type::kRemoved: out += c.file + " " + c.where + ": removed: " + c.old_text + "\n"; break;
      case Change::Type::kNumber:
        out += c.file + " " + c.where + ": " + c.old_text + " -> " + c.new_text + " (outside " + c.tolerance + ")\n";
        break;
      case Change::Type::kText: out += c.file + " " + c.where + ": " + c.old_text + " -> " + c.new_text + "\n"; break;
    }
  }
  const int cells = int(d.changes.size()) - added - removed;
  out += d.Equal() ? "equal: " : "CHANGED: ";
  out += std::to_string(d.files_compared) + " files and " + std::to_string(d.cells_compared) +
         " cells compared; " + std::to_string(cells) + " changed cells, " + std::to_string(added) +
         " added files, " + std::to_string(removed) + " removed files\n";
  return out;
}

}  // namespace smc::diff
