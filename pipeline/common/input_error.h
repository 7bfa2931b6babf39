#pragma once
// Bad input (a scenario, a model file, a command-line value): one exception type
// whose message names the file, the key, the line and what was expected.
// The runner turns it into exit status 2. Broken invariants are bugs and abort.
#include <stdexcept>
#include <string>

namespace smc {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 when the parser does not know it.
  InputError(std::string file, std::string key, int line, std::string expected);

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string file_, key_, expected_;
  int line_;
};

}  // namespace smc
