// libFuzzer harness of the members-file reader of `merge` (shards) (fuzz_targets.h); `make fuzz`.
#include "fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smc::fuzz::ReadShardBytes(data, size);
  return 0;
}
