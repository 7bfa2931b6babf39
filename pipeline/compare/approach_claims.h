#pragma once
// The chapter's four observations of the approach to periscope depth (Figures 35-36,
// docs/model.md: basic MIMO sliding mode, Eq. 209-219), judged on one reproduced run:
//   1. no overshoot on reaching periscope depth (the run's own measure, periscope/approach.h);
//   2. the largest trim angle during the depth change is about the printed one,
//      |max theta - printed| <= tolerance (deg);
//   3. the mean depth at periscope depth is the printed one, |mean - printed| <= tolerance (ft);
//   4. the command is not achieved on the printed side: the reproduced and the printed mean
//      both lie deeper (or both shallower) than the commanded depth.
// The tolerances are the scenario's (approach claims); the report (runner/approach_job.cc)
// prints the verdicts beside the thesis's words.
#include <cmath>
#include <string>
#include <vector>

#include "pipeline/common/schema.h"

namespace smc::compare {

// What the chapter prints about the approach, and how far a reproduction may be from it.
struct ApproachPrinted {
  double max_trim_deg = 0.0;
  double max_trim_tolerance_deg = 0.0;
  double mean_depth_ft = 0.0;
  double mean_depth_tolerance_ft = 0.0;

  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys (`chapter_claims`), JSON.
  static constexpr const char* kSchemaName = "ApproachPrinted";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("max_trim_deg", &max_trim_deg, Check([&] { return std::isfinite(max_trim_deg); }, "a finite angle in deg"));
    a->Visit("max_trim_tolerance_deg", &max_trim_tolerance_deg,
             Check([&] { return max_trim_tolerance_deg >= 0.0 && std::isfinite(max_trim_tolerance_deg); },
                   "a non-negative tolerance in deg"));
    a->Visit("mean_depth_ft", &mean_depth_ft, Check([&] { return std::isfinite(mean_depth_ft); }, "a finite depth in ft"));
    a->Visit("mean_depth_tolerance_ft", &mean_depth_tolerance_ft,
             Check([&] { return mean_depth_tolerance_ft >= 0.0 && std::isfinite(mean_depth_tolerance_ft); },
                   "a non-negative tolerance in ft"));
  }
};

// What one reproduced approach run gives for the four observations.
struct ApproachReproduced {
  bool no_overshoot = false;
  double max_trim_deg = 0.0;   // largest bow-up pitch between the step and the band
  double mean_depth_ft = 0.0;  // over the mean window at periscope depth
};

struct ApproachVerdicts {
  static constexpr int kObservations = 4;
  bool no_overshoot = false;           // 1
  bool max_trim_as_printed = false;    // 2
  bool mean_depth_as_printed = false;  // 3
  bool on_printed_side = false;        // 4
  int agree = 0;                       // how many of the four agree
};

// Observation 4 alone (also counted over the sea's realisations): (mean - command) and
// (printed mean - command) have the same sign, both nonzero.
bool OnPrintedSideOfCommand(double mean_depth_ft, double printed_mean_depth_ft,
                            double commanded_depth_ft);
// How many of `mean_depths_ft` (e.g. over the sea's realisations) are OnPrintedSideOfCommand.
int CountOnPrintedSide(const std::vector<double>& mean_depths_ft, double printed_mean_depth_ft,
                       double commanded_depth_ft);

ApproachVerdicts JudgeApproach(const ApproachPrinted& printed, double commanded_depth_ft,
                               const ApproachReproduced& run);

}  // namespace smc::compare
