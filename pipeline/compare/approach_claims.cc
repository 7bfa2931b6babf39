// The approach's four observations, thesis against one reproduced run (approach_claims.h).
#include "pipeline/compare/approach_claims.h"

#include <cmath>

namespace smc::compare {

std::string ApproachPrinted::Validate() const { return schema::Validate(*this); }

bool OnPrintedSideOfCommand(double mean_depth_ft, double printed_mean_depth_ft,
                            double commanded_depth_ft) {
  return (mean_depth_ft - commanded_depth_ft) * (printed_mean_depth_ft - commanded_depth_ft) > 0.0;
}

ApproachVerdicts JudgeApproach(const ApproachPrinted& printed, double commanded_depth_ft,
                               const ApproachReproduced& run) {
  ApproachVerdicts v;
  v.no_overshoot = run.no_overshoot;
  v.max_trim_as_printed =
      std::abs(run.max_trim_deg - printed.max_trim_deg) <= printed.max_trim_tolerance_deg;
  v.mean_depth_as_printed =
      std::abs(run.mean_depth_ft - printed.mean_depth_ft) <= printed.mean_depth_tolerance_ft;
  v.on_printed_side =
      OnPrintedSideOfCommand(run.mean_depth_ft, printed.mean_depth_ft, commanded_depth_ft);
  v.agree = int(v.no_overshoot) + int(v.max_trim_as_printed) + int(v.mean_depth_as_printed) +
            int(v.on_printed_side);
  return v;
}

int CountOnPrintedSide(const std::vector<double>& mean_depths_ft, double printed_mean_depth_ft,
                       double commanded_depth_ft) {
  int n = 0;
  for (double z : mean_depths_ft) n += OnPrintedSideOfCommand(z, printed_mean_depth_ft, commanded_depth_ft);
  return n;
}

}  // namespace smc::compare
