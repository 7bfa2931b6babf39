// libFuzzer harness of result.json in `diff` (fuzz_targets.h); `make fuzz`.
#include "fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smc::fuzz::DiffResultJsonBytes(data, size);
  return 0;
}
