#include "pipeline/ensemble/ensemble.h"

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>

#include "pipeline/common/cancellation.h"
#include "pipeline/common/not_a_number.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/common/units.h"
#include "pipeline/steady_state/steady_state.h"

namespace smc::ensemble {
namespace {

bool OneSternSlidingMode(const ControlLaw& law) {
  return law.family == LawFamily::kSlidingMode && law.controls() == 1 &&
         law.planes[0] == kStern;
}

// S_f of Eq. 190 from the settled w, theta, delta of the nominal plant.
double OffsetFromSettled(const ControlLaw& law, double eta, const steady::Row& row) {
  return law.phi(0) * (row.delta_rad - law.K(0, 0) * row.w_ft_s - law.K(0, 2) * row.theta_rad) /
             (law.Ks(0, 0) * eta) -
         law.S(0, 0) * row.w_ft_s - law.S(2, 0) * row.theta_rad;
}

// A two-plane design, built on the nominal model without waves: its law (for the report)
// and its loop (for the diagram); every member builds it again in its own sea.
PreparedDesign PrepareMimo(const EnsemblePlan& plan, const PlantCase& c, const DesignSpec& d) {
  PreparedDesign p;
  p.nominal_eta_crit = kNaN;
  if (d.variant != Variant::kMimo) {
    p.message = d.label + ": a periscope ensemble runs two-plane (mimo) designs only";
    return p;
  }
  const periscope::SeaCase calm{plan.periscope->sea, nullptr};
  const periscope::BuiltScheme b = BuildPeriscopeLoop(plan.nominal, calm, d.mimo, *plan.periscope);
  if (!b.ok()) {
    p.message = d.label + " (" + c.label + "): " + ToString(b.status) + ": " + b.message;
    return p;
  }
  p.law = b.problem.law;
  p.mimo_problem = b.problem;
  p.ok = true;
  return p;
}

PreparedDesign Prepare(const EnsemblePlan& plan, const PlantCase& c, const DesignSpec& d) {
  if (plan.periscope) return PrepareMimo(plan, c, d);
  PreparedDesign p;
  p.nominal_eta_crit = kNaN;
  if (d.variant == Variant::kMimo) {
    p.message = d.label + ": a two-plane (mimo) design needs a periscope ensemble";
    return p;
  }
  design::LawRequest request = d.law;
  if (d.eta_over_eta_crit >= 0) request.eta.assign(request.planes.size(), 1.0);
  const design::BuiltLaw built = design::BuildLaw(plan.nominal, request);
  if (!built.ok) {
    p.message = d.label + " (" + c.label + "): law not built: " + built.message;
    return p;
  }
  p.law = built.law;
  const steady::Request rq{plan.nominal, p.law, c.F_d_ft_s2, c.M_d_rad_s2, {}, -1};
  if (OneSternSlidingMode(p.law)) {
    const steady::EtaCrit ec = steady::CriticalGain(rq, steady::Mode::kConsistent);
    if (ec.ok()) p.nominal_eta_crit = ec.value;
    if (d.eta_over_eta_crit >= 0) {
      if (!ec.ok()) {
        p.message = d.label + " (" + c.label + "): nominal eta_crit not solved: " + ec.message;
        return p;
      }
      p.law.eta = Eigen::VectorXd::Constant(1, d.eta_over_eta_crit * ec.value);
    }
  } else if (d.eta_over_eta_crit >= 0) {
    p.message = d.label + ": eta_over_eta_crit needs a one-plane (stern) sliding mode law";
    return p;
  }
  if (d.variant == Variant::kLinear) p.law.eta.setZero();
  if (d.variant == Variant::kFeedforwardNonlinear) {
    const double eta = p.law.eta(0);
    const steady::Row settled =
        steady::SolveSteadyState(rq, steady::Mode::kConsistent, 2.0 * p.nominal_eta_crit);
    if (!settled.ok() || !(eta > 0)) {
      p.message = d.label + " (" + c.label + "): S_f (Eq. 190) not available: " +
                  (settled.ok() ? "eta must be positive" : settled.message);
      return p;
    }
    p.feedforward.kind = sim::FeedforwardKind::kConstantOffset;
    p.feedforward.sigma_offset = Eigen::VectorXd::Constant(1, OffsetFromSettled(p.law, eta, settled));
  }
  p.ok = true;
  return p;
}

Record RunOne(const EnsemblePlan& plan, const PreparedDesign& d, const MemberPlant& plant) {
  Record r;
  r.eta_crit = kNaN;
  const sim::Problem problem = MemberProblem(plan, d, plant);
  const sim::SimulationResult run = sim::Simulate(problem, plan.integrator);
  r.rhs_evaluations = run.rhs_evaluations;
  r.metrics = ComputeMemberMetrics(run, problem, plan.metrics);
  if (plan.member_critical_gain && OneSternSlidingMode(d.law)) {
    const steady::Request rq{plant.model, d.law, plant.F_d_ft_s2, plant.M_d_rad_s2, {}, -1};
    const steady::EtaCrit ec = steady::CriticalGain(rq, steady::Mode::kConsistent);
    if (ec.ok()) r.eta_crit = ec.value;
  }
  return r;
}

// Largest |theta| of the run against the envelope of the periscope protocol.
bool LeftEnvelope(const sim::Samples& s, double pitch_limit_deg) {
  for (double th : s.theta_rad)
    if (std::abs(th) * units::kRadToDeg >= pitch_limit_deg) return true;
  return false;
}

// One two-plane design on the member's plant in the member's sea (periscope_members.h).
Record RunMimo(const EnsemblePlan& plan, const DesignSpec& d, const periscope::SeaCase& sea,
               const MemberPlant& plant) {
  Record r;
  r.eta_crit = kNaN;
  const PeriscopeSetup& setup = *plan.periscope;
  periscope::BuiltScheme b = BuildPeriscopeLoop(plan.nominal, sea, d.mimo, setup);
  if (!b.ok()) {  // built on the nominal model once already (PrepareMimo): not expected
    r.metrics.status = MemberStatus::kDesignFailed;
    r.metrics.message = b.message;
    r.metrics.diverged = true;
    return r;
  }
  b.problem.model = plant.model;
  const sim::SimulationResult run = sim::Simulate(b.problem, plan.integrator);
  r.rhs_evaluations = run.rhs_evaluations;
  const bool left = run.ok() && LeftEnvelope(run.samples, setup.protocol.envelope_pitch_deg);
  r.metrics = ComputeMemberMetrics(run, b.problem, plan.metrics);
  if (left) {  // no samples: every number NaN, diverged
    r.metrics = ComputeMemberMetrics(sim::SimulationResult{}, b.problem, plan.metrics);
    r.metrics.status = MemberStatus::kLeftEnvelope;
    return r;
  }
  if (setup.approach && !r.metrics.diverged) {
    const periscope::ApproachScore a = periscope::ScoreApproach(run.samples, setup.approach_spec);
    r.metrics.overshoot_ft = a.overshoot_ft;
    r.metrics.time_to_reach_s = a.time_to_band_s;
    // (deg * pi) / 180, as the committed reports round it; deg * units::kDegToRad differs in
    // the last bit for most angles.
    r.metrics.max_abs_pitch_rad = a.max_theta_deg * std::numbers::pi / 180.0;
    r.metrics.settled = a.no_overshoot;
    r.metrics.steady_error_ft = a.mean_depth_ft - setup.approach_spec.target_depth_ft;
  }
  return r;
}

MemberResult RunPeriscopeMember(const PreparedEnsemble& e, std::uint64_t member) {
  const EnsemblePlan& plan = e.plan;
  MemberResult out;
  out.member = member;
  const periscope::SeaCase sea = MemberSea(plan.nominal, *plan.periscope, plan.seed, member, e.phase_base);
  out.sea_seed = sea.spec.realisation.seed;
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    const MemberPlant plant =
        DrawMemberPlant(plan.nominal, 0.0, 0.0, plan.cases[c].spread, plan.seed, member);
    out.factors.push_back(plant.factors);
    std::vector<Record> row;
    for (const DesignSpec& d : plan.designs) row.push_back(RunMimo(plan, d, sea, plant));
    out.records.push_back(std::move(row));
  }
  return out;
}

}  // namespace

sim::Problem MemberProblem(const EnsemblePlan& plan, const PreparedDesign& d,
                           const MemberPlant& plant) {
  if (plan.periscope) {
    sim::Problem problem = d.mimo_problem;
    problem.model = plant.model;
    return problem;
  }
  sim::Problem problem;
  problem.model = plant.model;
  problem.law = d.law;
  problem.depth_commands = plan.depth_commands;
  problem.initial_plant = plan.initial_plant;
  problem.feedforward = d.feedforward;
  problem.disturbance =
      std::make_shared<sim::ConstantDisturbance>(plant.F_d_ft_s2, plant.M_d_rad_s2);
  return problem;
}

MemberPlant NominalPlant(const EnsemblePlan& plan, const PlantCase& c) {
  MemberPlant p;
  p.model = plan.nominal;
  p.F_d_ft_s2 = c.F_d_ft_s2;
  p.M_d_rad_s2 = c.M_d_rad_s2;
  return p;
}

const char* ToString(Variant v) {
  switch (v) {
    case Variant::kBasic: return "basic";
    case Variant::kFeedforwardNonlinear: return "feedforward_nonlinear";
    case Variant::kIntegral: return "integral";
    case Variant::kLinear: return "linear";
    case Variant::kStateFeedback: return "state_feedback";
    case Variant::kMimo: return "mimo";
  }
  return "?";
}

bool PreparedEnsemble::ok() const { return Failures().empty(); }

std::string PreparedEnsemble::Failures() const {
  std::string out;
  for (const auto& per_case : designs)
    for (const PreparedDesign& d : per_case)
      if (!d.ok) out += d.message + ". ";
  return out;
}

PreparedEnsemble PrepareEnsemble(const EnsemblePlan& plan) {
  PreparedEnsemble e;
  e.plan = plan;
  for (const PlantCase& c : plan.cases) {
    std::vector<PreparedDesign> row;
    for (const DesignSpec& d : plan.designs) row.push_back(Prepare(plan, c, d));
    e.designs.push_back(std::move(row));
  }
  if (plan.periscope) e.phase_base = PhaseBaseField(plan.nominal, *plan.periscope);
  return e;
}

MemberResult RunMember(const PreparedEnsemble& e, std::uint64_t member) {
  ThrowIfCancelled();  // a cancelled ensemble starts no more members (cancellation.h)
  if (e.plan.periscope) return RunPeriscopeMember(e, member);
  MemberResult out;
  out.member = member;
  for (std::size_t c = 0; c < e.plan.cases.size(); ++c) {
    const PlantCase& pc = e.plan.cases[c];
    const MemberPlant plant = DrawMemberPlant(e.plan.nominal, pc.F_d_ft_s2, pc.M_d_rad_s2,
                                              pc.spread, e.plan.seed, member);
    out.factors.push_back(plant.factors);
    std::vector<Record> row;
    for (const PreparedDesign& d : e.designs[c]) row.push_back(RunOne(e.plan, d, plant));
    out.records.push_back(std::move(row));
  }
  return out;
}

std::vector<MemberResult> RunMembers(const PreparedEnsemble& e, std::uint64_t first,
                                     std::uint64_t last, int threads,
                                     const std::function<void(const MemberResult&)>& done) {
  std::vector<std::uint64_t> ids;
  for (std::uint64_t i = first; i < last; ++i) ids.push_back(i);
  std::mutex mutex;
  return ParallelMap(ids, threads, [&](std::uint64_t i) {
    MemberResult r = RunMember(e, i);
    if (done) {
      const std::lock_guard<std::mutex> lock(mutex);
      done(r);
    }
    return r;
  });
}

}  // namespace smc::ensemble
