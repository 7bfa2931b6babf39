#pragma once
// ENSEMBLE stage: Monte Carlo over uncertain plants (member_plant.h). Every design is
// designed once on the nominal model of each case and then run, unchanged, on every
// member's plant of that case (a paired comparison: the same plants for every design).
//
//   PrepareEnsemble  builds each (case, design) law on the nominal model, its nominal
//                    critical gain (consistent, Eq. 179) where eta is given as a ratio to
//                    it, and the nominal feedforward offset S_f (Eq. 190) where asked;
//   RunMember        member i: its plant per case (keyed on (seed, i) only), each design's
//                    run and its numbers (member_metrics.h), optionally the member's own
//                    critical gain; a pure function of (plan, i);
//   RunMembers       a range of members on local threads (ParallelMap), in member order.
// A plan with `periscope` set runs the two-plane designs of Tables 15-18 / Figures 35-36
// (DesignSpec::mimo) in waves, each member in its own sea (periscope_members.h).
// Aggregation is in aggregate.h. Nothing here reads files or writes reports.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/design/law_builder.h"
#include "pipeline/ensemble/member_metrics.h"
#include "pipeline/ensemble/member_plant.h"
#include "pipeline/ensemble/periscope_members.h"
#include "pipeline/simulate/simulate.h"

namespace smc::ensemble {

struct PlantCase {
  std::string label;                   // e.g. "moment, 10 %"
  double F_d_ft_s2 = 0.0, M_d_rad_s2 = 0.0;  // nominal steady load (trim)
  SpreadSpec spread;
};

enum class Variant { kBasic, kFeedforwardNonlinear, kIntegral, kLinear, kStateFeedback, kMimo };
const char* ToString(Variant v);

struct DesignSpec {
  std::string label;
  Variant variant = Variant::kBasic;
  design::LawRequest law;            // designed on the nominal model of each case
  // eta = eta_over_eta_crit * nominal consistent eta_crit (sliding mode, one plane); when
  // absent (< 0) the law's own eta is used.
  double eta_over_eta_crit = -1.0;
  // Variant::kMimo (periscope plans only): the two-plane design and where it comes from
  // (e.g. "Table 15, printed optimised, ss3_head").
  periscope::Design mimo;
  std::string source;
};

struct EnsemblePlan {
  SuboffModel nominal;
  std::uint64_t seed = 0;
  std::uint64_t members = 0;
  std::vector<PlantCase> cases;
  std::vector<DesignSpec> designs;
  std::vector<sim::DepthCommand> depth_commands = {sim::DepthCommand{}};
  std::array<double, kPlantStates> initial_plant{};
  sim::IntegratorOptions integrator;
  MetricOptions metrics;
  bool member_critical_gain = false;  // solve each member's eta_crit (stern sliding mode)
  // Set: a periscope-depth ensemble (every design kMimo; cases give spreads only, their
  // F_d, M_d are unused: the loads are the design's trim and the member's sea).
  std::shared_ptr<const PeriscopeSetup> periscope;
};

struct PreparedDesign {
  bool ok = false;
  std::string message;        // why the design failed (then no member runs it)
  ControlLaw law;             // with eta set
  sim::Feedforward feedforward;
  double nominal_eta_crit = 0.0;  // NaN when not applicable
  sim::Problem mimo_problem;      // kMimo: the loop on the nominal model without waves
};

struct PreparedEnsemble {
  EnsemblePlan plan;
  std::vector<std::vector<PreparedDesign>> designs;  // [case][design]
  // A periscope ensemble whose members draw only phases: the field whose table they share
  // (periscope_members.h PhaseBaseField); null otherwise.
  std::shared_ptr<const waves::WaveField> phase_base;
  bool ok() const;
  std::string Failures() const;  // one sentence per failed design
};

PreparedEnsemble PrepareEnsemble(const EnsemblePlan& plan);

// The closed loop that design `d` runs on `plant` (what RunMember integrates); the ensemble
// report draws its block diagrams from it (pipeline/diagram/).
sim::Problem MemberProblem(const EnsemblePlan& plan, const PreparedDesign& d,
                           const MemberPlant& plant);

// Case `c`'s nominal plant (no coefficient drawn): the plant each design is drawn on.
MemberPlant NominalPlant(const EnsemblePlan& plan, const PlantCase& c);

// One member's run of one design in one case.
struct Record {
  MemberMetrics metrics;
  double eta_crit = 0.0;  // member's consistent critical gain (NaN unless asked and applicable)
  long rhs_evaluations = 0;
};

struct MemberResult {
  std::uint64_t member = 0;
  std::uint64_t sea_seed = 0;               // periscope plans: the member's realisation (0: none)
  std::vector<MemberFactors> factors;       // [case]
  std::vector<std::vector<Record>> records;  // [case][design]
};

MemberResult RunMember(const PreparedEnsemble& e, std::uint64_t member);

// Members [first, last) on `threads` local threads, in member order. A cancel request
// (pipeline/common/cancellation.h) stops the members in progress at their next integrator
// step and starts no new one: RunMember and RunMembers then throw smc::Cancelled. `done` (may be empty)
// is called once per finished member, from the worker thread, serialised by a mutex.
std::vector<MemberResult> RunMembers(const PreparedEnsemble& e, std::uint64_t first,
                                     std::uint64_t last, int threads,
                                     const std::function<void(const MemberResult&)>& done = {});

}  // namespace smc::ensemble
