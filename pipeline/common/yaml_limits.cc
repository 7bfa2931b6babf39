#include "pipeline/common/yaml_limits.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "pipeline/common/input_error.h"
#include "pipeline/common/input_log.h"

namespace smc {
namespace fs = std::filesystem;
namespace {

int LineOf(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

struct TreeWalk {
  const std::string& file;
  std::size_t visited = 0;

  void Visit(const YAML::Node& node, const std::string& path, int depth) {
    if (++visited > kMaxYamlNodes)
      throw InputError(file, path, LineOf(node),
                       "at most " + std::to_string(kMaxYamlNodes) +
                           " values in the file (aliases counted as expanded)");
    if (!node.IsMap() && !node.IsSequence()) return;
    if (depth >= kMaxYamlDepth)
      throw InputError(file, path, LineOf(node),
                       "nesting at most " + std::to_string(kMaxYamlDepth) + " levels deep");
    if (node.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : node) Visit(item, path + "[" + std::to_string(i++) + "]", depth + 1);
      return;
    }
    std::map<std::string, int> lines;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar())
        throw InputError(file, path, LineOf(kv.first), "keys that are plain text, got a collection");
      const std::string key = kv.first.Scalar();
      const std::string child = path.empty() ? key : path + "." + key;
      const auto [it, fresh] = lines.emplace(key, LineOf(kv.first));
      if (!fresh)
        throw InputError(file, child, LineOf(kv.first),
                         "each key once in a mapping ('" + key + "' is also on line " +
                             std::to_string(it->second) + ")");
      Visit(kv.second, child, depth + 1);
    }
  }
};

}  // namespace

std::string ReadInputFile(const std::string& path) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) throw InputError(path, "", 0, "the file cannot be opened: it is missing");
  if (fs::is_directory(st)) throw InputError(path, "", 0, "a file, got a folder");
  if (!fs::is_regular_file(st)) throw InputError(path, "", 0, "a regular file");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputBytes)
    throw InputError(path, "", 0,
                     "a file of at most " + std::to_string(kMaxInputBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", 0, std::string("a readable file (") + std::strerror(errno) + ")");
  std::string text(static_cast<std::size_t>(ec ? 0 : size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad() || static_cast<std::size_t>(in.gcount()) != text.size())
    throw InputError(path, "", 0, "a readable file (reading it failed)");
  NoteInputRead(path, text);
  return text;
}

void CheckYamlTree(const YAML::Node& root, const std::string& file) {
  TreeWalk walk{file};
  walk.Visit(root, "", 0);
}

std::string ParseDecimal(const std::string& text, double* value) {
  static const std::regex kDecimal(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  static const std::regex kHex(R"([-+]?0[xX][0-9a-fA-F.]*([pP][-+]?[0-9]+)?)");
  if (text == ".inf" || text == "-.inf" || text == "+.inf" || text == ".nan" || text == ".Inf" ||
      text == ".NaN" || text == "-.Inf")
    return "a finite number, got '" + text + "'";
  if (!std::regex_match(text, kDecimal)) {
    if (std::regex_match(text, kHex)) return "a decimal number, got the hexadecimal '" + text + "'";
    return "a number, got '" + text + "'";
  }
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  if (std::isinf(v))
    return "a number within the range of a double (magnitude below 1.8e308), got '" + text +
           "' (out of range)";
  *value = v;
  return "";
}

}  // namespace smc
