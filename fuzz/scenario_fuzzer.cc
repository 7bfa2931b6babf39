// libFuzzer harness of the scenario loader (fuzz_targets.h); `make fuzz`.
#include "fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smc::fuzz::LoadScenarioBytes(data, size);
  return 0;
}
