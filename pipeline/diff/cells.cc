#include "pipeline/diff/cells.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "pipeline/common/input_error.h"

namespace smc::diff {

namespace {

double PrintedUnit(const std::string& text) {
  if (text.find_first_of("eE") != std::string::npos) return 0.0;
  const auto dot = text.find('.');
  if (dot == std::string::npos) return 0.0;  // an integer is a count: no rounding slack
  return std::pow(10.0, -double(text.size() - dot - 1));
}

bool IsWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

// Length of the number starting at s[i] (0 if none): [-+]?(d+(.d*)?|.d+)([eE][-+]?d+)?
size_t NumberLength(const std::string& s, size_t i) {
  size_t j = i;
  auto digit = [&](size_t k) { return k < s.size() && std::isdigit(static_cast<unsigned char>(s[k])); };
  if (j < s.size() && (s[j] == '-' || s[j] == '+')) ++j;
  size_t digits = 0;
  while (digit(j)) ++j, ++digits;
  if (j < s.size() && s[j] == '.' && digit(j + 1)) {
    ++j;
    while (digit(j)) ++j, ++digits;
  }
  if (digits == 0) return 0;
  if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
    size_t k = j + 1;
    if (k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
    if (digit(k)) {
      while (digit(k)) ++k;
      j = k;
    }
  }
  // A number glued to a following letter ("3rd", "2x") is text, except the imaginary unit
  // of "a+bi" (the 'i' itself stays text).
  const bool imaginary = j < s.size() && s[j] == 'i' && (j + 1 == s.size() || !IsWordChar(s[j + 1]));
  if (j < s.size() && !imaginary && (std::isalpha(static_cast<unsigned char>(s[j])) || s[j] == '_')) return 0;
  return j - i;
}

Row SplitFields(const std::vector<std::string>& fields, const std::vector<std::string>& header, int line) {
  Row row;
  row.line = line;
  row.fields = fields;
  for (size_t c = 0; c < fields.size(); ++c) {
    if (c) row.skeleton += ',', row.display += ',';
    row.display += fields[c];
    NumberCell cell;
    if (ParseNumber(fields[c], &cell)) {
      cell.column = c < header.size() ? header[c] : "column " + std::to_string(c + 1);
      row.numbers.push_back(cell);
      row.skeleton += '#';
    } else {
      row.skeleton += '"' + fields[c] + '"';
    }
  }
  return row;
}

}  // namespace

bool ParseNumber(const std::string& text, NumberCell* cell) {
  if (text.empty()) return false;
  double v = 0.0;
  std::string t = text;
  if (t == "inf" || t == "+inf") v = std::numeric_limits<double>::infinity();
  else if (t == "-inf") v = -std::numeric_limits<double>::infinity();
  else if (t == "nan") v = std::numeric_limits<double>::quiet_NaN();
  else {
    if (NumberLength(t, 0) != t.size()) return false;
    const char* begin = t.data() + (t[0] == '+' ? 1 : 0);
    const auto r = std::from_chars(begin, t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) return false;
  }
  cell->text = text;
  cell->value = v;
  cell->printed_unit = std::isfinite(v) ? PrintedUnit(text) : 0.0;
  return true;
}

std::vector<Row> CsvRows(const std::string& file, const std::string& content) {
  std::vector<Row> rows;
  std::vector<std::string> header, fields(1);
  int line = 1, row_line = 1;
  bool quoted = false, any = false;
  auto end_row = [&] {
    if (header.empty()) header = fields;
    rows.push_back(SplitFields(fields, header, row_line));
    fields.assign(1, "");
    any = false;
  };
  for (size_t i = 0; i < content.size(); ++i) {
    const char c = content[i];
    if (c == '\n') ++line;
    if (quoted) {
      if (c == '"' && i + 1 < content.size() && content[i + 1] == '"') fields.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else fields.back() += c;
    } else if (c == '"') {
      quoted = true, any = true;
    } else if (c == ',') {
      fields.emplace_back(), any = true;
    } else if (c == '\n') {
      end_row();
      row_line = line;
    } else if (c != '\r') {
      fields.back() += c, any = true;
    }
  }
  if (quoted) throw InputError(file, "csv", row_line, "a closing quote of the field opened on this line");
  if (any) end_row();
  return rows;
}

std::vector<Row> TextRows(const std::string& content) {
  std::vector<Row> rows;
  size_t start = 0;
  int line = 1;
  while (start < content.size()) {
    size_t end = content.find('\n', start);
    if (end == std::string::npos) end = content.size();
    const std::string s = content.substr(start, end - start);
    Row row;
    row.line = line++;
    row.display = s;
    for (size_t i = 0; i < s.size();) {
      const bool may_start = i == 0 || !IsWordChar(s[i - 1]);
      const size_t n = may_start ? NumberLength(s, i) : 0;
      NumberCell cell;
      if (n && ParseNumber(s.substr(i, n), &cell)) {
        row.numbers.push_back(cell);
        row.skeleton += '#';
        i += n;
      } else {
        row.skeleton += s[i++];
      }
    }
    rows.push_back(row);
    start = end + 1;
  }
  return rows;
}

}  // namespace smc::diff
