#pragma once
// Periscope-depth members (docs/robustness.md): the two-plane (bow and stern) designs of
// Tables 15-18 and Figures 35-36 run on a member's plant in the member's own sea.
//
// A member of a periscope ensemble meets
//   - its plant per case: the nominal model with rows w', q' of A and B drawn as for every
//     ensemble member (member_plant.h; Stream::kPlant), the same draws in every case;
//   - its sea: the ensemble's sea case (state, heading, components, band, calibrated wave
//     scales) in realisation MemberSeaSeed(seed, member) (Stream::kSea), built once per member
//     and met by every design in every case (paired: same plants and seas for every design).
//     With sea_per_member false every member meets the case's own realisation.
// Each design is designed on the NOMINAL model (periscope::BuildScheme: K, Ks from S and the
// nominal A, B; the full-state LQR on the nominal A, B; the trimmed start from the nominal
// linear loop) and then integrated on the member's plant. The wave and trim loads
// (TrimWaveDisturbance) come from the hull and the sea, not from the uncertain coefficients,
// so they are those of the nominal model.
//
// Two protocols:
//   station keeping  periscope::Protocol (Tables 15-18): z_cmd, trimmed start, numbers over
//                    [settle_s, t_end_s];
//   approach         periscope::ApproachSpec (Figures 35-36): the step from start to target
//                    depth; overshoot_ft, time_to_reach_s and max_abs_pitch_rad of the member's
//                    record then follow the chapter's definitions (approach.h ScoreApproach):
//                    the rise above the mean periscope depth before the mean window, the time
//                    to enter the wave band about that mean, and the largest bow-up trim during
//                    the depth change (rad). `settled` is no_overshoot (overshoot within the
//                    wave band) for approach members.
// A run that leaves the model's range (|theta| >= envelope_pitch_deg) counts as diverged.
#include <cstdint>
#include <memory>
#include <string>

#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/evaluate.h"

namespace smc::ensemble {

struct PeriscopeSetup {
  periscope::Case sea;           // calibrated scales; realisation.seed replaced per member
  bool sea_per_member = true;
  // Declared speed choices (docs/robustness.md; scenario keys wave_loads and sea_redraw). Both
  // false for the committed reports.
  //   vectorised_loads  the members' wave loads by the array kernels (waves::WaveFieldOptions::
  //                     vectorised_loads: within 1e-13 of each load's scale of the libm sum,
  //                     but a member's run is chaotic to such last-bit changes, so its samples
  //                     move; the ensemble's statistics are a different sample of the same law);
  //   phases_only       with sea_per_member: member i keeps the case's frequencies and draws
  //                     only its phases (those of realisation MemberSeaSeed(seed, i)), so every
  //                     member shares the case's table of station integrals (WaveField::
  //                     WithPhases) instead of building its own; a random-phase sea on fixed
  //                     (jittered once) frequencies instead of frequencies redrawn per member.
  bool vectorised_loads = false;
  bool phases_only = false;
  periscope::Protocol protocol;  // station keeping (and the envelope of both protocols)
  bool approach = false;         // the depth step of approach_spec instead
  periscope::ApproachSpec approach_spec;
};

// The member's realisation seed (never 0): from Stream::kSea of (seed, member).
std::uint64_t MemberSeaSeed(std::uint64_t seed, std::uint64_t member);

// The wave field every member of a phases_only setup shares the table of: the case's own
// realisation (null unless setup.sea_per_member && setup.phases_only).
std::shared_ptr<const waves::WaveField> PhaseBaseField(const SuboffModel& nominal,
                                                       const PeriscopeSetup& setup);

// The member's sea (its wave field built here: 40-100 ms; with phases_only, `phase_base`'s
// field with the member's phases, sharing its table), or the case's own realisation when
// !setup.sea_per_member.
periscope::SeaCase MemberSea(const SuboffModel& nominal, const PeriscopeSetup& setup,
                             std::uint64_t seed, std::uint64_t member,
                             const std::shared_ptr<const waves::WaveField>& phase_base = nullptr);

// The closed loop of `design` designed on `nominal` in `sea` under the setup's protocol (no
// simulation); !ok with the sentence when the design cannot be built.
periscope::BuiltScheme BuildPeriscopeLoop(const SuboffModel& nominal, const periscope::SeaCase& sea,
                                          const periscope::Design& design,
                                          const PeriscopeSetup& setup);

// The integrator options of the setup's protocol (as periscope::Evaluate / RunApproach).
sim::IntegratorOptions PeriscopeIntegrator(const PeriscopeSetup& setup);

}  // namespace smc::ensemble
