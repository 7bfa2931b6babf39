#pragma once
// docs/robustness.md: the cost of periscope-depth ensemble members in waves, for make bench.
// Each member is Table 15's ss3_head case (its calibrated wave scales) in its own sea
// realisation, the seed drawn from the member's sea stream (ensemble::Stream::kSea, keyed on
// (seed, member)), run with the optimised Table 15 design over the reporting protocol
// (400 s). Building the member's wave field (the table blocks its pitch needs, or with
// phases_only the shared table's) is part of the member's cost.
#include <string>

#include "models/suboff_model.h"
#include "pipeline/periscope/evaluate.h"

namespace smc::bench {

struct WaveEnsembleTiming {
  int members = 0;
  int threads = 0;
  double wall_s = 0.0;
  double process_s = 0.0;        // CPU time of all threads
  double rhs_per_member = 0.0;   // mean right-hand-side (wave-load) calls per member
  int failed = 0;                // members whose evaluation did not end ok
  double max_pitch_deg = 0.0;    // largest |theta| of any member (the table rows it needed)
  double ProjectedWallS(int members_wanted) const { return wall_s * members_wanted / members; }
};

// Runs `members` members (0 .. members-1) of seed `seed` on `threads` threads, each member's
// sea as an ensemble member's (ensemble::MemberSea) with the declared speed choices
// vectorised_loads and phases_only of ensemble::PeriscopeSetup.
WaveEnsembleTiming TimeWaveMembers(const SuboffModel& model, const periscope::SeaCase& sea,
                                   const periscope::Design& design,
                                   const periscope::Protocol& protocol, int members, int threads,
                                   unsigned long long seed, bool vectorised_loads, bool phases_only);

}  // namespace smc::bench
