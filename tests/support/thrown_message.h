#pragma once
// The message of the std::invalid_argument that `fn` throws, or `none` when it throws none:
// for tests that an invalid option or input is reported with its sentence.
#include <stdexcept>
#include <string>

namespace smc::test_support {

template <class Fn>
std::string InvalidArgumentText(Fn fn, const std::string& none = "") {
  try {
    fn();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return none;
}

}  // namespace smc::test_support
