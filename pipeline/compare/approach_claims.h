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
#include <vector>

namespace smc::compare {

// What the chapter prints about the approach, and how far a reproduction may be from it.
struct ApproachPrinted {
  double max_trim_deg = 0.0;
  double max_trim_tolerance_deg = 0.0;
  double mean_depth_ft = 0.0;
  double mean_depth_tolerance_ft = 0.0;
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
