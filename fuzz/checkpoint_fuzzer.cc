// libFuzzer harness of the checkpoint resume of `ensemble` (members files) (fuzz_targets.h); `make fuzz`.
#include "fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smc::fuzz::ResumeCheckpointBytes(data, size);
  return 0;
}
