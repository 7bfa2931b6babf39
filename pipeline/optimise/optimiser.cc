#include "pipeline/optimise/optimiser.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "pipeline/common/progress.h"
#include "pipeline/common/number_text.h"

namespace smc::opt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();


void ValidateVariables(const std::vector<Variable>& variables) {
  if (variables.empty()) throw std::invalid_argument("Minimise: no variables were given.");
  for (const Variable& v : variables) {
    const std::string who = "Variable '" + v.name + "'";
    if (!std::isfinite(v.initial))
      throw std::invalid_argument(who + ": initial is " + Num(v.initial, 6) + "; it must be finite.");
    if (!(v.scale > 0.0) || !std::isfinite(v.scale))
      throw std::invalid_argument(who + ": scale is " + Num(v.scale, 6) +
                                  "; it must be positive and finite.");
    if (v.lower && std::isnan(*v.lower)) throw std::invalid_argument(who + ": lower is NaN.");
    if (v.upper && std::isnan(*v.upper)) throw std::invalid_argument(who + ": upper is NaN.");
    if (v.lower && v.upper && !(*v.lower < *v.upper))
      throw std::invalid_argument(who + ": lower " + Num(*v.lower, 6) + " is not below upper " +
                                  Num(*v.upper, 6) + ".");
    if ((v.lower && v.initial < *v.lower) || (v.upper && v.initial > *v.upper))
      throw std::invalid_argument(
          who + ": initial " + Num(v.initial, 6) + " lies outside its bounds [" +
          (v.lower ? Num(*v.lower, 6) : "-inf") + ", " + (v.upper ? Num(*v.upper, 6) : "inf") + "].");
  }
}

double MaxOf(const std::vector<double>& c) {
  double m = -kInf;
  for (double v : c) m = std::isnan(v) ? kInf : std::max(m, v);
  return m;
}

// Everything one Minimise call owns; NLopt's callbacks reach it through void*.
struct Run {
  const std::vector<Variable>& variables;
  const Objective& objective;
  const std::vector<Constraint>& constraints;
  const Options& options;
  const std::function<void(const Progress&)>& progress;

  std::vector<EvaluationRecord> history;
  std::vector<double> last_z;  // z of history.back()
  int failed = 0;
  std::string first_failure_status;
  std::optional<size_t> best_feasible;  // index into history
  std::exception_ptr error;             // thrown by a user function; rethrown later
  std::vector<double> lb, ub;           // bounds in z
  bool budget_spent = false;            // SLSQP: a gradient would pass max_evaluations

  std::vector<double> Unscale(const std::vector<double>& z) const {
    std::vector<double> x(z.size());
    for (size_t i = 0; i < z.size(); ++i) {
      const Variable& v = variables[i];
      x[i] = v.initial + v.scale * z[i];
      if (v.lower) x[i] = std::max(x[i], *v.lower);
      if (v.upper) x[i] = std::min(x[i], *v.upper);
    }
    return x;
  }

  EvaluationRecord Evaluate(const std::vector<double>& x) const {
    EvaluationRecord r;
    r.x = x;
    Evaluation e = objective(x);
    r.status = std::move(e.status);
    r.ok = e.ok && std::isfinite(e.value);
    if (e.ok && !r.ok)
      r.status = "objective returned a non-finite value (" + Num(e.value, 6) + ")" +
                 (r.status.empty() ? "" : ": " + r.status);
    const double severity =
        std::isfinite(e.failure_severity) ? std::clamp(e.failure_severity, 0.0, 1.0) : 1.0;
    r.value = r.ok ? e.value : options.failure_penalty * (1.0 + (e.ok ? 1.0 : severity)) / 2.0;
    r.constraints.reserve(constraints.size());
    for (const Constraint& c : constraints) r.constraints.push_back(c(x));
    r.feasible = r.ok && MaxOf(r.constraints) <= options.constraint_tolerance;
    return r;
  }

  // COBYLA evaluates f and then every c_j at the same point; the constraints are
  // computed here with f so that each point is recorded whole.
  double ObjectiveAt(const std::vector<double>& z) {
    EvaluationRecord r = Evaluate(Unscale(z));
    if (!r.ok) {
      if (failed == 0) first_failure_status = r.status;
      ++failed;
    }
    if (r.feasible && (!best_feasible || r.value < history[*best_feasible].value))
      best_feasible = history.size();
    const double value = r.value;
    history.push_back(std::move(r));
    last_z = z;
    if (progress) {
      Progress p;
      p.evaluations = static_cast<int>(history.size());
      if (best_feasible) p.best_feasible_value = history[*best_feasible].value;
      p.last_value = value;
      p.last_ok = history.back().ok;
      progress(p);
    }
    return value;
  }

  // Forward-difference step along z_i, backward where the upper bound is nearer.
  double Step(const std::vector<double>& z, size_t i) const {
    const double h = options.fd_step_scaled;
    return z[i] + h > ub[i] ? -h : h;
  }

  // SLSQP: f(z) and, when asked, its forward-difference gradient (n more evaluations).
  double ObjectiveWithGradient(const std::vector<double>& z, std::vector<double>& grad) {
    const size_t needed = 1 + grad.size();
    if (history.size() + needed > static_cast<size_t>(options.max_evaluations)) {
      if (history.empty()) ObjectiveAt(z);  // the initial point is always evaluated
      budget_spent = true;
      throw nlopt::forced_stop();
    }
    const double f = ObjectiveAt(z);
    for (size_t i = 0; i < grad.size(); ++i) {
      std::vector<double> zi = z;
      const double h = Step(z, i);
      zi[i] += h;
      grad[i] = (ObjectiveAt(zi) - f) / h;
    }
    return f;
  }

  double ConstraintWithGradient(size_t j, const std::vector<double>& z, std::vector<double>& grad) {
    const double c = ConstraintAt(j, z);
    for (size_t i = 0; i < grad.size(); ++i) {
      std::vector<double> zi = z;
      const double h = Step(z, i);
      zi[i] += h;
      const double ci = constraints[j](Unscale(zi));
      grad[i] = ((std::isfinite(ci) ? ci : options.failure_penalty) - c) / h;
    }
    return c;
  }

  double ConstraintAt(size_t j, const std::vector<double>& z) {
    const double c = (!history.empty() && z == last_z) ? history.back().constraints[j]
                                                       : constraints[j](Unscale(z));
    return std::isfinite(c) ? c : options.failure_penalty;
  }
};

struct ConstraintData {
  Run* run;
  size_t index;
};

// Exceptions must not cross NLopt's C code: keep the user's, stop NLopt with its own.
double ObjectiveThunk(const std::vector<double>& z, std::vector<double>& grad, void* data) {
  Run& run = *static_cast<Run*>(data);
  if (run.budget_spent) throw nlopt::forced_stop();
  try {
    return run.options.algorithm == Algorithm::kSlsqp ? run.ObjectiveWithGradient(z, grad)
                                                      : run.ObjectiveAt(z);
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (...) {
    run.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

double ConstraintThunk(const std::vector<double>& z, std::vector<double>& grad, void* data) {
  auto& d = *static_cast<ConstraintData*>(data);
  try {
    return d.run->options.algorithm == Algorithm::kSlsqp
               ? d.run->ConstraintWithGradient(d.index, z, grad)
               : d.run->ConstraintAt(d.index, z);
  } catch (...) {
    d.run->error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

Point MakePoint(const EvaluationRecord& r) {
  Point p;
  p.x = r.x;
  p.ok = r.ok;
  p.value = r.value;
  p.constraints = r.constraints;
  p.max_constraint = MaxOf(r.constraints);
  p.feasible = r.feasible;
  return p;
}

std::string StopSentence(nlopt::result code, const Options& o) {
  const bool sqp = o.algorithm == Algorithm::kSlsqp;
  switch (code) {
    case nlopt::XTOL_REACHED:
      return sqp ? "SLSQP's step fell to xtol_rel_scaled = " + Num(o.xtol_rel_scaled, 6) + "."
                 : "COBYLA's trust radius fell to xtol_rel_scaled = " + Num(o.xtol_rel_scaled, 6) + ".";
    case nlopt::FTOL_REACHED:
      return "The best objective changed by less than ftol_rel = " + Num(o.ftol_rel, 6) +
             " (relative) between trust radii.";
    case nlopt::MAXEVAL_REACHED:
      return "Stopped after max_evaluations = " + std::to_string(o.max_evaluations) +
             " evaluations without meeting the tolerances.";
    case nlopt::STOPVAL_REACHED:
      return "The stop value was reached.";
    case nlopt::SUCCESS:
      return sqp ? "SLSQP reported success." : "COBYLA reported success.";
    default:
      return std::string(sqp ? "SLSQP" : "COBYLA") + " stopped with " + ResultCodeName(code) + ".";
  }
}

}  // namespace

const char* ToString(Algorithm a) { return a == Algorithm::kSlsqp ? "sqp" : "cobyla"; }

std::string Options::Validate() const { return schema::Validate(*this); }

std::string ResultCodeName(int nlopt_code) {
  switch (static_cast<nlopt::result>(nlopt_code)) {
    case nlopt::FAILURE:
      return "NLOPT_FAILURE";
    case nlopt::INVALID_ARGS:
      return "NLOPT_INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY:
      return "NLOPT_OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED:
      return "NLOPT_ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP:
      return "NLOPT_FORCED_STOP";
    case nlopt::SUCCESS:
      return "NLOPT_SUCCESS";
    case nlopt::STOPVAL_REACHED:
      return "NLOPT_STOPVAL_REACHED";
    case nlopt::FTOL_REACHED:
      return "NLOPT_FTOL_REACHED";
    case nlopt::XTOL_REACHED:
      return "NLOPT_XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED:
      return "NLOPT_MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED:
      return "NLOPT_MAXTIME_REACHED";
    default:
      return "NLOPT_UNKNOWN_RESULT_" + std::to_string(nlopt_code);
  }
}

namespace {

// The NLopt problem of a run: the algorithm, the bounds in z, the callbacks and the stops.
void SetUp(nlopt::opt& opt, Run& run, std::vector<ConstraintData>& constraint_data) {
  const size_t n = run.variables.size();
  const Options& options = run.options;
  std::vector<double> lb(n, -HUGE_VAL), ub(n, HUGE_VAL);
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = run.variables[i];
    if (v.lower) lb[i] = (*v.lower - v.initial) / v.scale;
    if (v.upper) ub[i] = (*v.upper - v.initial) / v.scale;
  }
  run.lb = lb;
  run.ub = ub;
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_min_objective(ObjectiveThunk, &run);
  constraint_data.resize(run.constraints.size());
  for (size_t j = 0; j < run.constraints.size(); ++j) {
    constraint_data[j] = {&run, j};
    opt.add_inequality_constraint(ConstraintThunk, &constraint_data[j], options.constraint_tolerance);
  }
  opt.set_maxeval(options.max_evaluations);
  opt.set_xtol_abs(options.xtol_rel_scaled);
  opt.set_ftol_rel(options.ftol_rel);
  opt.set_initial_step(options.initial_step_scaled);
}

// How NLopt's run ended: its code, and a sentence when it ended by an exception.
struct Stop {
  nlopt::result code = nlopt::FAILURE;
  std::string failure_text;
};

Stop Optimize(nlopt::opt& opt, Run& run, std::vector<double>& z, double& f_nlopt) {
  Stop stop;
  try {
    stop.code = opt.optimize(z, f_nlopt);
  } catch (const nlopt::roundoff_limited&) {
    stop = {nlopt::ROUNDOFF_LIMITED, "COBYLA stopped: rounding errors limited progress."};
  } catch (const nlopt::forced_stop&) {
    stop = {nlopt::FORCED_STOP, "COBYLA was stopped."};
    if (run.budget_spent && !run.error) stop = {nlopt::MAXEVAL_REACHED, ""};
  } catch (const std::bad_alloc&) {
    stop = {nlopt::OUT_OF_MEMORY, "NLopt ran out of memory."};
  } catch (const std::invalid_argument& e) {
    stop = {nlopt::INVALID_ARGS, std::string("NLopt rejected its arguments: ") + e.what()};
  } catch (const std::runtime_error& e) {
    stop = {nlopt::FAILURE, std::string("NLopt failed: ") + e.what()};
  }
  return stop;
}

OptimiserStatus StatusOf(nlopt::result code) {
  switch (code) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED: return OptimiserStatus::kConverged;
    case nlopt::MAXEVAL_REACHED: return OptimiserStatus::kMaxEvaluations;
    case nlopt::MAXTIME_REACHED:
    case nlopt::ROUNDOFF_LIMITED:
    case nlopt::FORCED_STOP: return OptimiserStatus::kStopped;
    default: return OptimiserStatus::kFailed;
  }
}

// NLopt returns a vertex of its simplex and that vertex's f, both from a point it evaluated;
// the vertex's coordinates are updated by sums, so they may differ from the evaluated x by
// rounding. The evaluated point with exactly that f nearest to the returned x (nearest overall
// if no f matches); then the answer: NLopt's point, or the best feasible one when it is better.
void ChoosePoint(const Run& run, const std::vector<double>& z_nlopt, double f_nlopt, Result& r) {
  const size_t n = run.variables.size();
  auto distance = [&](const EvaluationRecord& e) {
    double d = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double dz = (e.x[i] - run.variables[i].initial) / run.variables[i].scale - z_nlopt[i];
      d += dz * dz;
    }
    return d;
  };
  const EvaluationRecord* match = nullptr;
  for (int pass = 0; pass < 2 && match == nullptr; ++pass)
    for (const EvaluationRecord& e : run.history)
      if ((pass == 1 || e.value == f_nlopt) && (match == nullptr || distance(e) < distance(*match)))
        match = &e;
  if (match != nullptr) {
    r.nlopt_point = MakePoint(*match);
  } else {
    r.nlopt_point.x = run.Unscale(z_nlopt);
    r.nlopt_point.value = f_nlopt;
  }
  if (run.best_feasible) r.best_feasible = MakePoint(run.history[*run.best_feasible]);
  const bool take_nlopt =
      r.nlopt_point.feasible && (!r.best_feasible || r.nlopt_point.value <= r.best_feasible->value);
  const Point& chosen = (take_nlopt || !r.best_feasible) ? r.nlopt_point : *r.best_feasible;
  r.chosen = (take_nlopt || !r.best_feasible) ? "nlopt" : "best_feasible";
  r.x = chosen.x;
  r.value = chosen.value;
  r.constraints = chosen.constraints;
  r.feasible = chosen.feasible;
}

// What stopped and what was chosen, in sentences.
std::string ResultMessage(const Result& r, const Stop& stop, const Options& options) {
  std::string m = stop.failure_text.empty() ? StopSentence(stop.code, options) : stop.failure_text;
  if (!r.nlopt_point.feasible && r.best_feasible)
    m += " NLopt's final point is not feasible (" +
         (r.nlopt_point.ok ? "max constraint " + Num(r.nlopt_point.max_constraint, 6) +
                                 " > tolerance " + Num(options.constraint_tolerance, 6)
                           : std::string("its evaluation failed")) +
         "); the best feasible evaluated point is reported instead.";
  else if (r.chosen == "best_feasible")
    m += " An earlier evaluated point was better than NLopt's final one and is reported.";
  if (!r.feasible) m += " No evaluated point satisfied every constraint.";
  if (r.failed_evaluations > 0)
    m += " " + std::to_string(r.failed_evaluations) + " of " + std::to_string(r.evaluations) +
         " evaluations failed (first: " + r.first_failure_status + ") and were penalised.";
  return m;
}

void ReportFinished(const Run& run, const Result& r) {
  Progress p;
  p.evaluations = r.evaluations;
  if (r.best_feasible) p.best_feasible_value = r.best_feasible->value;
  if (!run.history.empty()) {
    p.last_value = run.history.back().value;
    p.last_ok = run.history.back().ok;
  }
  p.finished = true;
  run.progress(p);
}

}  // namespace

const char* ToString(OptimiserStatus status) {
  switch (status) {
    case OptimiserStatus::kConverged: return "converged";
    case OptimiserStatus::kMaxEvaluations: return "max_evaluations";
    case OptimiserStatus::kStopped: return "stopped";
    case OptimiserStatus::kFailed: return "failed";
  }
  return "?";
}

Result Minimise(const std::vector<Variable>& variables, const Objective& objective,
                const std::vector<Constraint>& constraints, const Options& options,
                const std::function<void(const Progress&)>& progress) {
  ValidateVariables(variables);
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument(why);
  if (!objective) throw std::invalid_argument("Minimise: the objective is empty.");
  for (size_t j = 0; j < constraints.size(); ++j)
    if (!constraints[j])
      throw std::invalid_argument("Minimise: constraint " + std::to_string(j) + " is empty.");

  const size_t n = variables.size();
  Run run{variables, objective, constraints, options, progress, {}, {}, 0, {}, {}, {}, {}, {}, false};
  run.history.reserve(static_cast<size_t>(options.max_evaluations));
  nlopt::opt opt(options.algorithm == Algorithm::kSlsqp ? nlopt::LD_SLSQP : nlopt::LN_COBYLA,
                 static_cast<unsigned>(n));
  std::vector<ConstraintData> constraint_data;
  SetUp(opt, run, constraint_data);
  std::vector<double> z(n, 0.0);
  double f_nlopt = HUGE_VAL;
  const Stop stop = Optimize(opt, run, z, f_nlopt);
  if (run.error) std::rethrow_exception(run.error);

  Result r;
  r.nlopt_code = static_cast<int>(stop.code);
  r.nlopt_status = ResultCodeName(stop.code);
  r.status = StatusOf(stop.code);
  r.evaluations = static_cast<int>(run.history.size());
  r.failed_evaluations = run.failed;
  r.first_failure_status = run.first_failure_status;
  if (!run.history.empty()) {
    r.initial_ok = run.history.front().ok;
    r.initial_value = run.history.front().value;
  }
  ChoosePoint(run, z, f_nlopt, r);
  r.message = ResultMessage(r, stop, options);
  if (progress) ReportFinished(run, r);
  r.history = std::move(run.history);
  return r;
}

std::string Result::BriefReport() const {
  std::ostringstream s;
  s << nlopt_status << (ok() ? " (converged)" : " (not converged)") << ", " << evaluations
    << " evaluations, " << failed_evaluations << " failed\n";
  s << "objective " << (initial_ok ? Num(initial_value, 6) : "failed") << " -> " << Num(value, 6)
    << (feasible ? ", feasible" : ", INFEASIBLE") << " (" << chosen << " point)\n";
  s << message;
  return s.str();
}

std::function<void(const Progress&)> TerminalProgress(std::string label, std::FILE* stream) {
  if (stream == nullptr) return [](const Progress&) {};
  ProgressBoard& board = ProgressBoard::For(stream);
  return [label = std::move(label), &board](const Progress& p) {
    if (!board.terminal() && !p.finished) return;
    char best[32] = "-", last[32] = "failed";
    if (p.best_feasible_value) std::snprintf(best, sizeof best, "%.4g", *p.best_feasible_value);
    if (p.last_ok) std::snprintf(last, sizeof last, "%.4g", p.last_value);
    const std::string line = "  [" + label + "] eval " + std::to_string(p.evaluations) + "  best " +
                             best + "  last " + last;
    if (p.finished) board.Finish(label, line);
    else board.Update(label, line);
  };
}

}  // namespace smc::opt
