#include "pipeline/ensemble/ensemble.h"

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include "pipeline/common/parallel_map.h"
#include "pipeline/steady_state/steady_state.h"

namespace smc::ensemble {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

PreparedDesign Prepare(const EnsemblePlan& plan, const PlantCase& c, const DesignSpec& d) {
  PreparedDesign p;
  p.nominal_eta_crit = kNaN;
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
    if (ec.ok) p.nominal_eta_crit = ec.value;
    if (d.eta_over_eta_crit >= 0) {
      if (!ec.ok) {
        p.message = d.label + " (" + c.label + "): nominal eta_crit not solved: " + ec.status;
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
    if (!settled.ok || !(eta > 0)) {
      p.message = d.label + " (" + c.label + "): S_f (Eq. 190) not available: " +
                  (settled.ok ? "eta must be positive" : settled.status);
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
    if (ec.ok) r.eta_crit = ec.value;
  }
  return r;
}

}  // namespace

sim::Problem MemberProblem(const EnsemblePlan& plan, const PreparedDesign& d,
                           const MemberPlant& plant) {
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
  return e;
}

MemberResult RunMember(const PreparedEnsemble& e, std::uint64_t member) {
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
