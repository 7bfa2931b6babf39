// The same inputs give the same numbers on one thread or many: the jobs are run
// serially and through the parallel map, and their results (provenance aside) compared.
#include <gtest/gtest.h>

#include "pipeline/common/parallel_map.h"
#include "pipeline/runner/job.h"

namespace smc::runner {
namespace {

TEST(Determinism, SerialAndParallelRunsGiveIdenticalResults) {
  std::vector<scenario::Scenario> scenarios;
  for (const char* name : {"table13", "table14", "gain_audit", "figure28", "figure32"})
    scenarios.push_back(
        scenario::LoadScenario(std::string(SMC_SOURCE_ROOT) + "/scenarios/" + name + ".yaml"));
  auto numbers = [](const scenario::Scenario& s) {
    nlohmann::json r = RunJob(s).result;
    r.erase("provenance");
    return r.dump();
  };
  const auto serial = ParallelMap(scenarios, 1, numbers);
  const auto parallel = ParallelMap(scenarios, 2, numbers);
  ASSERT_EQ(serial.size(), parallel.size());
  for (size_t i = 0; i < serial.size(); ++i) EXPECT_EQ(serial[i], parallel[i]) << scenarios[i].name;
}

}  // namespace
}  // namespace smc::runner
