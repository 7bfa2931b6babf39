#pragma once
// Strict reading of YAML mappings (after Drake's yaml_io_options): every key a
// reader does not ask for is an error, as is a missing key, a wrong type, a
// non-finite number or a matrix of the wrong size. Errors are InputError with
// the file, the dotted key path and the 1-based line.
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "pipeline/common/input_error.h"

namespace smc {

// Loads a YAML file; a missing file, a folder, a syntax error, a duplicate key, nesting
// deeper than kMaxYamlDepth or more than kMaxYamlNodes nodes is an InputError
// (yaml_limits.h).
YAML::Node LoadYamlFile(const std::string& path);
// The same for text already in memory (`path` names it in messages; the fuzz harness).
YAML::Node ParseYamlText(const std::string& text, const std::string& path);

class YamlMap {
 public:
  // node must be a mapping, else InputError naming `path`.
  YamlMap(const YAML::Node& node, std::string file, std::string path);

  bool Has(const std::string& key) const;
  double Number(const std::string& key);
  std::optional<double> OptionalNumber(const std::string& key);
  double NumberOr(const std::string& key, double fallback);
  int Integer(const std::string& key);  // within [-1e9, 1e9]
  // A whole number over the full range of std::uint64_t, in digits (a seed).
  std::uint64_t Unsigned(const std::string& key);
  std::string String(const std::string& key);
  // A text usable as one path component (a report folder name): letters, digits, '_',
  // '-', '.', at most 64 characters, not starting with '.' (so not '.' or '..').
  std::string PathComponent(const std::string& key);
  std::string StringOr(const std::string& key, const std::string& fallback);
  // One of `allowed`, else an error listing them.
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed);
  bool Bool(const std::string& key);
  bool BoolOr(const std::string& key, bool fallback);
  // expected_size 0: any non-empty length.
  std::vector<double> Vector(const std::string& key, size_t expected_size = 0);
  std::vector<std::string> Strings(const std::string& key);
  // A list of `rows` lists of `cols` numbers.
  Eigen::MatrixXd Matrix(const std::string& key, int rows, int cols);
  YamlMap Map(const std::string& key);
  // The raw node, marked as read (for tagged variants and free-form data).
  YAML::Node Raw(const std::string& key);

  // Throws InputError for the first key that was never read.
  void Finish() const;

  const std::string& file() const { return file_; }
  std::string KeyPath(const std::string& key) const;
  int LineOf(const std::string& key) const;
  int line() const;
  const YAML::Node& node() const { return node_; }

  [[noreturn]] void Fail(const std::string& key, const std::string& expected) const;

 private:
  YAML::Node Require(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

// A number is a plain (unquoted, untagged) YAML 1.2 decimal: [-+]?(.d+|d+(.d*)?)([eE][-+]?d+)?,
// finite and within the range of a double; anything else is refused with what was found.
// Helpers for a sequence node (file and key for error messages).
double ScalarNumber(const YAML::Node& node, const std::string& file, const std::string& key);
std::vector<double> NumberList(const YAML::Node& node, const std::string& file,
                               const std::string& key, size_t expected_size = 0);

}  // namespace smc
