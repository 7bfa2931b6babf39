#include "pipeline/diff/tree_io.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "pipeline/common/input_error.h"

namespace fs = std::filesystem;

namespace smc::diff {

std::vector<std::string> ListFiles(const std::string& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir, "report tree", 0, "a folder of reports (as written by `reproduce`)");
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir).generic_string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "file", 0, "a readable file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json ParseJson(const fs::path& path) {
  const std::string text = ReadFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const size_t upto = std::min<size_t>(e.byte, text.size());
    const int line = 1 + int(std::count(text.begin(), text.begin() + long(upto), '\n'));
    throw InputError(path.string(), "json", line, std::string("valid JSON (") + e.what() + ")");
  }
}

}  // namespace smc::diff
