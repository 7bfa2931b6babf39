#include "pipeline/periscope/optimise_design.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>

#include "pipeline/common/not_a_number.h"
#include "pipeline/common/number_text.h"

namespace smc::periscope {

std::string ProtocolKey(const Protocol& p) { return schema::Key(p); }

std::string CaseKey(const SeaCase& sea) {
  return schema::Key(sea.spec) + (sea.field ? " waves" : " no waves");
}

std::string DesignKey(const Design& d) {
  std::string k = std::string("{") + ToString(d.scheme) + " x";
  for (double v : ToVector(d)) k += " " + Num(v, 17);
  k += " phi " + Num(d.phi(0), 17) + " " + Num(d.phi(1), 17) + " R " + Num(d.R_diag(0), 17) + " " +
       Num(d.R_diag(1), 17) + "}";
  return k;
}

std::string OptimisationSetup::Validate() const { return schema::Validate(*this); }

namespace {

// Scale and bounds of one design variable (optimise_design.h).
opt::Variable MakeVariable(const std::string& name, double x0) {
  opt::Variable v;
  v.name = name;
  v.initial = x0;
  auto rel = [&](double floor) { return 0.25 * std::max(std::abs(x0), floor); };
  if (name.rfind("S_theta", 0) == 0) v.scale = rel(0.05);
  else if (name.rfind("S_zI", 0) == 0) v.scale = rel(0.001);
  else if (name.rfind("S_z", 0) == 0) v.scale = rel(0.01);
  else if (name.rfind("eta", 0) == 0) {
    v.scale = 0.01;
    v.lower = 0.001;
    v.upper = 0.5;
  } else if (name == "H_klb") {
    v.scale = 1.0;
    v.lower = 0.0;
    v.upper = 40.0;
  } else if (name == "F_klb") {
    v.scale = 1.0;
    v.lower = -10.0;
    v.upper = 10.0;
  } else if (name == "w_co_rad_s") {
    v.scale = 0.05;
    v.lower = 0.02;
    v.upper = 2.0;
  } else if (name.rfind("log10_Q", 0) == 0) {
    v.scale = 0.5;
    v.lower = -4.0;
    v.upper = 6.0;
  } else {
    throw std::logic_error("MakeVariable: no scale for design variable '" + name + "'");
  }
  // Keep the initial value inside its bounds (a printed value outside is still a start).
  if (v.lower) v.lower = std::min(*v.lower, x0);
  if (v.upper) v.upper = std::max(*v.upper, x0);
  return v;
}

}  // namespace

const char* ToString(SeaPerEvaluation p) {
  return p == SeaPerEvaluation::kRedraw ? "redraw" : "fixed";
}

std::uint64_t EvaluationSeed(std::uint64_t stream_seed, int evaluation) {
  if (evaluation == 0) return stream_seed;
  std::uint64_t z = stream_seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(evaluation);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;  // splitmix64 finaliser
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

namespace {

// The sea evaluation k meets (see SeaPerEvaluation); its wave field is built here, not cached
// (each is used once).
SeaCase SeaOfEvaluation(const SuboffModel& model, const SeaCase& sea, SeaPerEvaluation p, int k) {
  if (p == SeaPerEvaluation::kFixed || k == 0 || !sea.field) return sea;
  SeaCase drawn = sea;
  drawn.spec.realisation.seed = EvaluationSeed(sea.spec.realisation.seed, k);
  drawn.field = BuildWaveField(model, drawn.spec);
  return drawn;
}

// What the objective saw at each evaluation, beside the optimiser's own history.
struct SeenEvaluation {
  std::uint64_t seed = 0;
  double mean_depth_ft = kNaN;
};

std::vector<TraceEntry> MakeTrace(const opt::Result& r, const std::vector<SeenEvaluation>& seen) {
  std::vector<TraceEntry> trace;
  for (std::size_t k = 0; k < r.history.size(); ++k) {
    const opt::EvaluationRecord& h = r.history[k];
    TraceEntry t;
    t.index = static_cast<int>(k);
    t.seed = k < seen.size() ? seen[k].seed : 0;
    t.x = h.x;
    t.ok = h.ok;
    t.feasible = h.feasible;
    t.rms_error_ft = h.ok ? h.value : kNaN;
    t.mean_depth_ft = h.ok && k < seen.size() ? seen[k].mean_depth_ft : kNaN;
    t.status = h.ok ? (h.feasible ? "ok" : "constraint not met") : h.status;
    trace.push_back(std::move(t));
  }
  return trace;
}

int BestSeen(const std::vector<TraceEntry>& trace) {
  int best = -1;
  for (const TraceEntry& t : trace)
    if (t.feasible && (best < 0 || t.rms_error_ft < trace[best].rms_error_ft)) best = t.index;
  return best;
}

}  // namespace

const char* ToString(ObjectiveKind kind) {
  return kind == ObjectiveKind::kRmsAboutMean ? "rms_about_mean" : "rms_about_command";
}

ErrorMetrics Score(const Evaluation& e, ObjectiveKind kind) {
  if (!e.ok()) return {kNaN, kNaN, kNaN};
  const sim::DepthMetrics& m = e.metrics;
  if (kind == ObjectiveKind::kRmsAboutMean)
    return {m.mean_depth_ft, m.rms_about_mean_ft, m.max_abs_about_mean_ft};
  return {m.mean_depth_ft, m.rms_about_command_ft, m.max_abs_about_command_ft};
}

std::vector<opt::Variable> DesignVariables(const Design& initial) {
  const std::vector<std::string> names = VariableNames(initial.scheme);
  const std::vector<double> x0 = ToVector(initial);
  std::vector<opt::Variable> vars;
  for (std::size_t i = 0; i < names.size(); ++i) vars.push_back(MakeVariable(names[i], x0[i]));
  return vars;
}

OptimisedDesign OptimiseDesign(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                               const OptimisationSetup& setup) {
  if (const std::string why = setup.search.Validate(); !why.empty())
    throw std::invalid_argument("OptimisationSetup.search: " + why);
  if (const std::string why = setup.reporting.Validate(); !why.empty())
    throw std::invalid_argument("OptimisationSetup.reporting: " + why);
  if (!std::isfinite(setup.max_real_eigenvalue))
    throw std::invalid_argument("OptimisationSetup.max_real_eigenvalue must be finite.");

  OptimisedDesign out;
  out.case_name = sea.spec.name;
  out.scheme = initial.scheme;
  out.initial = initial;
  out.variables = DesignVariables(initial);

  // The constraint is asked right after the objective at the same x (optimiser.cc): reuse the
  // eigenvalue of that evaluation, else build the loop (cheap: no simulation).
  struct Last {
    std::vector<double> x;
    double max_real = 0.0;
    bool built = false;
  };
  auto last = std::make_shared<Last>();
  auto seen = std::make_shared<std::vector<SeenEvaluation>>();
  const opt::Objective objective = [&, last, seen](const std::vector<double>& x) {
    const Design d = FromVector(initial, x);
    const int k = static_cast<int>(seen->size());
    const SeaCase here = SeaOfEvaluation(model, sea, setup.sea_per_evaluation, k);
    const Evaluation e = Evaluate(model, here, d, setup.search);
    seen->push_back({here.spec.realisation.seed, e.ok() ? e.metrics.mean_depth_ft : kNaN});
    last->x = x;
    last->built = e.status != EvalStatus::kDesignFailed && e.status != EvalStatus::kInvalidInput;
    last->max_real = e.max_real_eigenvalue;
    opt::Evaluation r;
    r.ok = e.ok();
    r.status = e.ok() ? "" : std::string(ToString(e.status)) + ": " + e.message;
    r.value = e.ok() ? Score(e, setup.objective).rms_error_ft : 0.0;
    // A run that diverges late is graded nearer to one that survives (optimiser.h).
    r.failure_severity = 1.0 - std::clamp(e.survived_s / setup.search.t_end_s, 0.0, 1.0);
    return r;
  };
  const opt::Constraint constraint = [&, last](const std::vector<double>& x) {
    if (x == last->x && last->built) return last->max_real - setup.max_real_eigenvalue;
    const BuiltScheme b = BuildScheme(model, sea, FromVector(initial, x), setup.search);
    if (!b.ok()) return std::numeric_limits<double>::infinity();
    return b.max_real_eigenvalue - setup.max_real_eigenvalue;
  };
  std::function<void(const opt::Progress&)> progress;
  if (!setup.label.empty()) progress = opt::TerminalProgress(setup.label);
  out.optimiser = opt::Minimise(out.variables, objective, {constraint}, setup.options, progress);
  out.sea_per_evaluation = setup.sea_per_evaluation;
  out.trace = MakeTrace(out.optimiser, *seen);
  out.best_seen = BestSeen(out.trace);

  out.optimised = FromVector(initial, out.optimiser.x);
  out.initial_report = Evaluate(model, sea, initial, setup.reporting);
  out.optimised_report = Evaluate(model, sea, out.optimised, setup.reporting);
  out.initial_metrics = Score(out.initial_report, setup.objective);
  out.optimised_metrics = Score(out.optimised_report, setup.objective);
  const BuiltScheme b = BuildScheme(model, sea, out.optimised, setup.reporting);
  out.constraint_met = b.ok() && b.max_real_eigenvalue < setup.max_real_eigenvalue;
  if (!out.optimiser.feasible)
    out.flag = out.optimiser.failed_evaluations == out.optimiser.evaluations
                   ? "every evaluated design failed in simulation (a failed point counts as "
                     "infeasible); the result is COBYLA's last point."
                   : "no evaluated design met the constraint max Re(eig) < " +
                         Num(setup.max_real_eigenvalue, 17) + "; the result is COBYLA's last point.";
  else if (!out.constraint_met)
    out.flag = "the optimised design breaks the constraint max Re(eig) < " +
               Num(setup.max_real_eigenvalue, 17) + " (" +
               (b.ok() ? "max Re = " + Num(b.max_real_eigenvalue, 17) : b.message) + ").";
  if (!out.optimised_report.ok())
    out.flag += std::string(out.flag.empty() ? "" : " ") +
                "The optimised design fails at the reporting protocol: " +
                ToString(out.optimised_report.status) + ": " + out.optimised_report.message;
  return out;
}

std::string OptimisationKey(const SeaCase& sea, const Design& initial,
                            const OptimisationSetup& setup) {
  return "optimise " + CaseKey(sea) + " " + DesignKey(initial) + " " + schema::Key(setup);
}

}  // namespace smc::periscope
