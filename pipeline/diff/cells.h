#pragma once
// The cells of a report file, as the report diff reads them.
//
// A CSV file is rows of fields (RFC 4180 quoting); a text file (table.md, index.md, an SVG)
// is lines. Either way each row is split into text and numbers: a field, or a run of a
// line, that reads as a number in full is a number cell, everything else is text. The
// "skeleton" of a row is its text with each number replaced by '#': two rows whose
// skeletons are equal are the same row, and their numbers are compared pairwise.
#include <string>
#include <vector>

namespace smc::diff {

struct NumberCell {
  std::string text;         // as printed
  double value = 0.0;
  double printed_unit = 0;  // 10^-decimals; 0 for an integer (a count) or an exponent form
  std::string column;       // CSV header of the column; empty for text lines
};

struct Row {
  int line = 0;              // 1-based line in the file
  std::string skeleton;      // text with numbers as '#'
  std::string display;       // the row as printed, for messages
  std::vector<std::string> fields;  // CSV fields (unquoted); empty for text lines
  std::vector<NumberCell> numbers;
};

// Parses `text` as a number in full ("-0.9768", "1e-3", "inf", "-inf", "nan"); false if
// any character is left over.
bool ParseNumber(const std::string& text, NumberCell* cell);

// Rows of a CSV file; the first row is the header and names the columns of the others.
// InputError (file, "csv", line, "a closing quote") on an unterminated quoted field.
std::vector<Row> CsvRows(const std::string& file, const std::string& content);

// Lines of a text file. A number starts where the previous character is not a letter,
// digit, '_' or '.', so "table13" and "b96f9d2" stay text.
std::vector<Row> TextRows(const std::string& content);

}  // namespace smc::diff
