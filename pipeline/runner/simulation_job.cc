// Placeholder until this kind is built: it computes nothing and says so.
#include "pipeline/runner/job.h"

namespace smc::runner {

JobOutput RunSimulation(const scenario::Scenario& s) {
  JobOutput out;
  out.title = s.name + ": kind '" + s.kind + "' is not built yet";
  out.markdown = "Nothing was computed.\n";
  out.summary = "not built";
  out.solver_failures = true;
  return out;
}

}  // namespace smc::runner
