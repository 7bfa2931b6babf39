#pragma once
// Figures 28-33 as the tests run them: the shipped scenario of a figure, prepared and
// simulated by the response stage (response.h). Shared by tests/response/figure_runs_test.cc
// (the runs and their forms) and tests/runner/simulation_job_test.cc (the job's report).
#include <string>
#include <vector>

#include "pipeline/response/response.h"
#include "pipeline/scenario/scenario.h"

namespace smc::test_support {

inline scenario::Scenario Figure(int n) {
  return scenario::LoadScenario(std::string(SMC_SOURCE_ROOT) + "/scenarios/figure" +
                                std::to_string(n) + ".yaml");
}

struct Simulated {
  scenario::Scenario s;
  response::PreparedFigure figure;
  std::vector<response::RunOutcome> runs;
};

inline Simulated SimulateScenario(int n) {
  Simulated out{Figure(n), {}, {}};
  out.figure = response::PrepareFigure(out.s);
  out.runs = response::SimulateFigure(out.figure);
  return out;
}

}  // namespace smc::test_support
