#include "pipeline/common/strict_yaml.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "pipeline/common/yaml_limits.h"

namespace smc {
namespace {

int NodeLine(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "a mapping";
}

// Where each document of a YAML stream starts (the events of their content are ignored).
struct DocumentStarts : YAML::EventHandler {
  int documents = 0;
  YAML::Mark second;
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (documents++ == 1) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YAML::Node LoadYamlFile(const std::string& path) {
  return ParseYamlText(ReadInputFile(path), path);
}

YAML::Node ParseYamlText(const std::string& text, const std::string& path) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
    // A second document is refused rather than ignored. Not YAML::LoadAll: on some malformed
    // input (",nnameame: ble13\nki: t", found by the fuzzer) its parser yields empty
    // documents forever; here the parser is asked for two documents at most.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    if (parser.HandleNextDocument(starts) && parser.HandleNextDocument(starts)) {
      const int line = starts.second.line >= 0 ? starts.second.line + 1 : 0;
      throw InputError(path, "", line,
                       "one YAML document (a second one starts here; a scenario or model is one document)");
    }
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(path, "", e.mark.line >= 0 ? e.mark.line + 1 : 0,
                     "nesting at most " + std::to_string(kMaxYamlDepth) +
                         " levels deep (the parser's own depth limit was exceeded)");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", e.mark.line >= 0 ? e.mark.line + 1 : 0,
                     "valid YAML (" + e.msg + ")");
  }
  CheckYamlTree(doc, path);
  return doc;
}

double ScalarNumber(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar())
    throw InputError(file, key, NodeLine(node), "a number, got " + Describe(node));
  const std::string& text = node.Scalar();
  // "?": a plain scalar of the file; "": a value the program wrote back (a default).
  const std::string& tag = node.Tag();
  if (tag != "?" && tag != "" && tag != "tag:yaml.org,2002:float" && tag != "tag:yaml.org,2002:int")
    throw InputError(file, key, NodeLine(node),
                     "a plain decimal number, got " +
                         std::string(node.Tag() == "!" ? "the quoted text '" + text + "'"
                                                       : "'" + text + "' tagged " + node.Tag()));
  double value = 0.0;
  const std::string why = ParseDecimal(text, &value);
  if (!why.empty()) throw InputError(file, key, NodeLine(node), why);
  return value;
}

std::vector<double> NumberList(const YAML::Node& node, const std::string& file,
                               const std::string& key, size_t expected_size) {
  if (!node.IsSequence() || node.size() == 0)
    throw InputError(file, key, NodeLine(node),
                     "a list of " +
                         (expected_size ? std::to_string(expected_size) : std::string("some")) +
                         " numbers, got " + Describe(node));
  if (expected_size != 0 && node.size() != expected_size)
    throw InputError(file, key, NodeLine(node),
                     "a list of " + std::to_string(expected_size) + " numbers, got " +
                         std::to_string(node.size()));
  std::vector<double> out;
  for (size_t i = 0; i < node.size(); ++i)
    out.push_back(ScalarNumber(node[i], file, key + "[" + std::to_string(i) + "]"));
  return out;
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap())
    throw InputError(file_, path_, NodeLine(node_), "a mapping, got " + Describe(node_));
}

std::string YamlMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int YamlMap::line() const { return NodeLine(node_); }

int YamlMap::LineOf(const std::string& key) const {
  for (const auto& kv : node_)
    if (kv.first.Scalar() == key) return NodeLine(kv.second);
  return NodeLine(node_);
}

void YamlMap::Fail(const std::string& key, const std::string& expected) const {
  throw InputError(file_, KeyPath(key), LineOf(key), expected);
}

bool YamlMap::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlMap::Require(const std::string& key) {
  read_.insert(key);
  YAML::Node child = node_[key];
  if (!child) throw InputError(file_, KeyPath(key), line(), "this key is missing");
  return child;
}

double YamlMap::Number(const std::string& key) {
  return ScalarNumber(Require(key), file_, KeyPath(key));
}

std::optional<double> YamlMap::OptionalNumber(const std::string& key) {
  read_.insert(key);
  if (!Has(key) || node_[key].IsNull()) return std::nullopt;
  return Number(key);
}

double YamlMap::NumberOr(const std::string& key, double fallback) {
  read_.insert(key);
  if (Has(key)) return Number(key);
  node_[key] = fallback;  // the resolved scenario shows the default
  return fallback;
}

int YamlMap::Integer(const std::string& key) {
  const double v = Number(key);
  if (v != std::floor(v) || std::abs(v) > 1e9)
    Fail(key, "a whole number from -1000000000 to 1000000000, got " + node_[key].Scalar());
  return static_cast<int>(v);
}

std::uint64_t YamlMap::Unsigned(const std::string& key) {
  const YAML::Node child = Require(key);
  const std::string expected = "a whole number from 0 to 18446744073709551615 (2^64 - 1), written in digits";
  const std::string& tag = child.Tag();
  if (!child.IsScalar() || (tag != "?" && tag != "" && tag != "tag:yaml.org,2002:int"))
    Fail(key, expected + ", got " + Describe(child));
  const std::string& text = child.Scalar();
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    Fail(key, expected + ", got '" + text + "'");
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) Fail(key, expected + ", got '" + text + "' (out of range)");
  return v;
}

std::string YamlMap::String(const std::string& key) {
  YAML::Node child = Require(key);
  if (!child.IsScalar() || child.Scalar().empty()) Fail(key, "a text value, got " + Describe(child));
  return child.Scalar();
}

std::string YamlMap::PathComponent(const std::string& key) {
  const std::string value = String(key);
  const bool safe_chars = value.find_first_not_of(
                              "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") ==
                          std::string::npos;
  if (!safe_chars || value.size() > 64 || value.front() == '.')
    Fail(key, "one safe file name: letters, digits, '_', '-', '.', at most 64 characters, not "
              "starting with '.', got '" + value + "'");
  return value;
}

std::string YamlMap::StringOr(const std::string& key, const std::string& fallback) {
  read_.insert(key);
  if (Has(key)) return String(key);
  node_[key] = fallback;
  return fallback;
}

std::string YamlMap::Choice(const std::string& key, const std::vector<std::string>& allowed) {
  const std::string value = String(key);
  for (const auto& a : allowed)
    if (a == value) return value;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  Fail(key, "one of [" + list + "], got '" + value + "'");
}

bool YamlMap::Bool(const std::string& key) {
  YAML::Node child = Require(key);
  const std::string s = child.IsScalar() ? child.Scalar() : "";
  if (s == "true") return true;
  if (s == "false") return false;
  Fail(key, "true or false, got " + Describe(child));
}

bool YamlMap::BoolOr(const std::string& key, bool fallback) {
  read_.insert(key);
  if (Has(key)) return Bool(key);
  node_[key] = fallback;
  return fallback;
}

std::vector<double> YamlMap::Vector(const std::string& key, size_t expected_size) {
  return NumberList(Require(key), file_, KeyPath(key), expected_size);
}

std::vector<std::string> YamlMap::Strings(const std::string& key) {
  YAML::Node child = Require(key);
  if (!child.IsSequence() || child.size() == 0) Fail(key, "a list of names, got " + Describe(child));
  std::vector<std::string> out;
  for (const auto& item : child) {
    if (!item.IsScalar()) Fail(key, "a list of names, got an entry that is " + Describe(item));
    out.push_back(item.Scalar());
  }
  return out;
}

Eigen::MatrixXd YamlMap::Matrix(const std::string& key, int rows, int cols) {
  YAML::Node child = Require(key);
  const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
  if (!child.IsSequence() || static_cast<int>(child.size()) != rows)
    Fail(key, "a " + shape + " matrix (a list of " + std::to_string(rows) + " rows), got " +
                  Describe(child));
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    const std::string row_key = KeyPath(key) + "[" + std::to_string(r) + "]";
    if (!child[r].IsSequence() || static_cast<int>(child[r].size()) != cols)
      throw InputError(file_, row_key, NodeLine(child[r]),
                       "a row of " + std::to_string(cols) + " numbers (" + shape + " matrix), got " +
                           Describe(child[r]));
    for (int c = 0; c < cols; ++c)
      m(r, c) = ScalarNumber(child[r][c], file_, row_key + "[" + std::to_string(c) + "]");
  }
  return m;
}

YamlMap YamlMap::Map(const std::string& key) { return YamlMap(Require(key), file_, KeyPath(key)); }

YAML::Node YamlMap::Raw(const std::string& key) { return Require(key); }

void YamlMap::Finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!read_.count(key)) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      throw InputError(file_, KeyPath(key), NodeLine(kv.first),
                       "unknown key (known here: " + known + ")");
    }
  }
}

}  // namespace smc
