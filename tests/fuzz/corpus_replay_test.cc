// Every input of the committed seed corpus (fuzz/corpus/{scenario,model}: the scenario-error
// cases of the test suite, the shipped scenarios and every crash the fuzzer ever found;
// fuzz/corpus/{shard,checkpoint,result_json}: members files and result.json files, valid and
// hostile) is loaded: accepted or refused with the error of bad input, never another
// exception or a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fuzz/fuzz_targets.h"

namespace smc::fuzz {
namespace {
namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int Replay(const std::string& corpus, void (*target)(const std::uint8_t*, std::size_t)) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(SMC_SOURCE_ROOT) / "fuzz" / "corpus" / corpus)) {
    const std::string bytes = Read(e.path());
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    ++n;
  }
  return n;
}

TEST(CorpusReplay, ScenarioLoaderNeverFailsOtherThanByInputError) {
  EXPECT_GT(Replay("scenario", &LoadScenarioBytes), 50);
}

TEST(CorpusReplay, ModelLoaderNeverFailsOtherThanByInputError) {
  EXPECT_GT(Replay("model", &LoadModelBytes), 5);
}

TEST(CorpusReplay, ShardReaderNeverFailsOtherThanByInputError) {
  EXPECT_GT(Replay("shard", &ReadShardBytes), 15);
}

TEST(CorpusReplay, CheckpointResumeNeverFailsOtherThanByInputError) {
  EXPECT_GT(Replay("checkpoint", &ResumeCheckpointBytes), 15);
}

TEST(CorpusReplay, ResultJsonDiffNeverFailsOtherThanByInputError) {
  EXPECT_GT(Replay("result_json", &DiffResultJsonBytes), 10);
}

}  // namespace
}  // namespace smc::fuzz
