#include "pipeline/common/input_error.h"

namespace smc {
namespace {
std::string Compose(const std::string& file, const std::string& key, int line,
                    const std::string& expected) {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) out.append(":").append(std::to_string(line));
  out.append(": key '").append(key.empty() ? std::string("<root>") : key);
  out.append("': ").append(expected);
  return out;
}
}  // namespace

InputError::InputError(std::string file, std::string key, int line, std::string expected)
    : std::runtime_error(Compose(file, key, line, expected)),
      file_(std::move(file)),
      key_(std::move(key)),
      expected_(std::move(expected)),
      line_(line) {}

}  // namespace smc
