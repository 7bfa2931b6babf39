#pragma once
// Running a shipped scenario (scenarios/<name>.yaml) through its job, in process.
#include <string>

#include "pipeline/runner/job.h"

namespace smc::test_support {

inline runner::JobOutput RunScenarioNamed(const std::string& name) {
  return runner::RunJob(
      scenario::LoadScenario(std::string(SMC_SOURCE_ROOT) + "/scenarios/" + name + ".yaml"));
}

}  // namespace smc::test_support
