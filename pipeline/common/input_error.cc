#include "pipeline/common/input_error.h"

namespace smc {
namespace {
std::string Compose(const std::string& file, const std::string& key, int line,
                    const std::string& expected) {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line > 0) where += ":" + std::to_string(line);
  return where + ": key '" + (key.empty() ? std::string("<root>") : key) + "': " + expected;
}
}  // namespace

InputError::InputError(std::string file, std::string key, int line, std::string expected)
    : std::runtime_error(Compose(file, key, line, expected)),
      file_(std::move(file)),
      key_(std::move(key)),
      expected_(std::move(expected)),
      line_(line) {}

}  // namespace smc
