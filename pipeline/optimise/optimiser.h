#pragma once
// The optimisation stage: derivative-free constrained minimisation of an objective
// computed by simulation, as the thesis did with MATLAB's CONSTR for Eq. 220-221,
// 228-229 and 233-234 (docs/periscope_depth.md). NLopt's COBYLA (nlopt::LN_COBYLA,
// Powell 1994) takes CONSTR's place. The stage is generic: it sees a vector of
// named real variables, an objective and inequality constraints, nothing else.
//
// Problem solved
//   minimise    f(x)                 x = (x_1 ... x_n), the Variables
//   subject to  c_j(x) <= 0          j = 1 ... m  (e.g. max Re eig(A22 - A21 S2^T) - E)
//               lower_i <= x_i <= upper_i   where given
//
// Scaling
//   COBYLA works on z_i = (x_i - initial_i) / scale_i, so z = 0 is the initial
//   guess and a unit step in z is a "typical change" of every variable: a trust
//   region that is round in z is sensible whatever the units of x (ft, klb, rad/s).
//   The initial trust radius (rhobeg) is Options::initial_step_scaled in z; COBYLA
//   stops with NLOPT_XTOL_REACHED when its radius falls to Options::xtol_rel_scaled,
//   i.e. when no step larger than xtol_rel_scaled * scale_i in any x_i is being
//   tried (NLopt xtol_abs on z). Bounds are passed to COBYLA in z; the objective is
//   never evaluated outside them (x is clamped after unscaling against rounding).
//
// Failed evaluations
//   An objective returning Evaluation{ok = false} (the simulation diverged) or a
//   non-finite value is not an error: the point is given the penalty
//     f = Options::failure_penalty * (1 + severity) / 2,   severity in [0, 1]
//   (Evaluation::failure_severity, 1 unless the objective grades it; e.g. the fraction of
//   the simulated horizon lost), counted in Result::failed_evaluations and never chosen as
//   the result. The grading gives COBYLA a slope out of a region where every design fails
//   (a start that diverges late is nearer to one that survives than a start that diverges
//   at once); any successful point, f << failure_penalty / 2, is still far better. An
//   exception thrown by the objective or a constraint stops the optimisation and is
//   rethrown from Minimise unchanged (it is a bug or bad input, not a divergence).
//   A non-finite constraint value makes the point infeasible; COBYLA is handed
//   failure_penalty in its place.
//
// Best feasible point
//   COBYLA returns the best vertex of its last simplex by its merit function, which
//   may violate a constraint. Minimise keeps, itself, the evaluated point with the
//   lowest objective among those that succeeded and satisfy every c_j <= tolerance.
//   Result::x is NLopt's point when that point is feasible and no worse than the
//   best feasible one, otherwise the best feasible one; when no evaluated point was
//   feasible it is NLopt's point with feasible = false. Both are kept in the Result.
//
// Second algorithm: SQP (docs/periscope_depth.md)
//   Options::algorithm = kSlsqp runs NLopt's SLSQP (NLOPT_LD_SLSQP, Kraft 1988), sequential
//   quadratic programming as MATLAB's CONSTR that the thesis used, with forward-difference
//   gradients in z: each gradient costs n more evaluations of the objective at
//   z + fd_step_scaled e_i (backward where the bound is nearer than the step), each recorded
//   in the history like any other evaluation; the constraint's gradient differences the
//   constraint functions alone (no objective call). max_evaluations bounds every objective
//   evaluation, differences included: a gradient that would pass it stops the search with
//   NLOPT_MAXEVAL_REACHED.
//
// Determinism and threads
//   COBYLA is deterministic (its simplex perturbations use a local LCG with a fixed
//   seed); there is no restart, no clock, no global state. The same inputs give
//   bit-identical Results, and several Minimise calls may run in parallel threads
//   provided the objective and constraints they are given are themselves safe to
//   call concurrently (each call of Minimise calls its own functions serially).
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/common/schema.h"

namespace smc::opt {

struct Variable {
  std::string name;
  double initial = 0.0;
  double scale = 1.0;  // typical change, > 0: the optimiser works on (x - initial) / scale
  std::optional<double> lower, upper;  // lower < upper, lower <= initial <= upper
};

enum class Algorithm { kCobyla, kSlsqp };
const char* ToString(Algorithm a);  // "cobyla" | "sqp"

struct Options {
  Algorithm algorithm = Algorithm::kCobyla;
  double fd_step_scaled = 1e-3;       // SLSQP: forward-difference step in z, > 0
  int max_evaluations = 200;          // objective evaluations, >= 1 (NLopt maxeval)
  double xtol_rel_scaled = 1e-4;      // final trust radius in z (see Scaling), >= 0
  double ftol_rel = 1e-6;             // NLopt ftol_rel, >= 0 (0 disables)
  double initial_step_scaled = 1.0;   // initial trust radius in z, > 0
  double constraint_tolerance = 0.0;  // c_j(x) <= tolerance counts as feasible, >= 0
  double failure_penalty = 1e6;       // f assigned to a failed evaluation, finite
  // "" when valid, otherwise one sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON.
  static constexpr const char* kSchemaName = "Options";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    auto finite_at_least = [](double v, double lo) { return v >= lo && std::isfinite(v); };
    a->Choice("algorithm", &algorithm, {{Algorithm::kCobyla, "cobyla"}, {Algorithm::kSlsqp, "sqp"}});
    a->Visit("fd_step_scaled", &fd_step_scaled,
             Check([&] { return fd_step_scaled > 0.0 && std::isfinite(fd_step_scaled); },
                   "a positive step in scaled variables"));
    a->Visit("max_evaluations", &max_evaluations,
             Check([&] { return max_evaluations >= 1; }, "an evaluation budget of at least 1"));
    a->Visit("xtol_rel_scaled", &xtol_rel_scaled,
             Check([&] { return finite_at_least(xtol_rel_scaled, 0.0); },
                   "a finite final trust radius >= 0 in scaled variables"));
    a->Visit("ftol_rel", &ftol_rel,
             Check([&] { return finite_at_least(ftol_rel, 0.0); }, "a finite relative tolerance >= 0 (0: none)"));
    a->Visit("initial_step_scaled", &initial_step_scaled,
             Check([&] { return initial_step_scaled > 0.0 && std::isfinite(initial_step_scaled); },
                   "a positive initial trust radius in scaled variables"));
    a->Visit("constraint_tolerance", &constraint_tolerance,
             Check([&] { return finite_at_least(constraint_tolerance, 0.0); },
                   "a finite tolerance >= 0 on the constraints"));
    a->Visit("failure_penalty", &failure_penalty,
             Check([&] { return std::isfinite(failure_penalty); }, "a finite penalty"));
  }
};

// What one evaluation of the objective returns.
struct Evaluation {
  bool ok = true;      // false: the simulation diverged (point penalised)
  double value = 0.0;  // objective, meaningful only when ok
  std::string status;  // why it failed (or any note), reported with the count
  double failure_severity = 1.0;  // when !ok: in [0, 1] (clamped), grades the penalty
};

using Objective = std::function<Evaluation(const std::vector<double>& x)>;
using Constraint = std::function<double(const std::vector<double>& x)>;  // <= 0 feasible

// Sent to the progress callback after every evaluation, and once more at the end
// with finished = true.
struct Progress {
  int evaluations = 0;
  std::optional<double> best_feasible_value;  // empty until a feasible point is seen
  double last_value = 0.0;                    // as COBYLA saw it (penalty if failed)
  bool last_ok = true;
  bool finished = false;
};

// One evaluated point, in the order COBYLA asked for them.
struct EvaluationRecord {
  std::vector<double> x;            // unscaled
  bool ok = true;                   // objective succeeded with a finite value
  double value = 0.0;               // objective, or the graded failure penalty when !ok
  std::string status;               // Evaluation::status
  std::vector<double> constraints;  // c_j(x)
  bool feasible = false;            // ok and every c_j <= constraint_tolerance
};

// A point with everything known about it.
struct Point {
  std::vector<double> x;  // unscaled
  bool ok = false;
  double value = 0.0;
  std::vector<double> constraints;
  double max_constraint = 0.0;  // max_j c_j (-inf when there are no constraints)
  bool feasible = false;
};

// How a search ended (the status shape of docs/conventions.md: a code, a message, ok()).
enum class OptimiserStatus {
  kConverged,       // NLopt's SUCCESS, STOPVAL, FTOL or XTOL reached
  kMaxEvaluations,  // the evaluation budget was spent first (MAXEVAL_REACHED)
  kStopped,         // stopped otherwise (ROUNDOFF_LIMITED, FORCED_STOP, MAXTIME_REACHED)
  kFailed,          // NLopt failed (FAILURE, INVALID_ARGS, OUT_OF_MEMORY)
};
const char* ToString(OptimiserStatus status);  // converged | max_evaluations | stopped | failed

struct Result {
  OptimiserStatus status = OptimiserStatus::kFailed;
  std::string message;       // one or more sentences: what stopped, what was chosen
  bool ok() const { return status == OptimiserStatus::kConverged; }
  int nlopt_code = 0;        // nlopt::result value
  std::string nlopt_status;  // its name, e.g. "NLOPT_XTOL_REACHED" (ResultCodeName)

  // The answer: see "Best feasible point" above.
  std::vector<double> x;
  double value = 0.0;
  std::vector<double> constraints;
  bool feasible = false;
  std::string chosen;  // "nlopt" or "best_feasible"

  Point nlopt_point;                   // the evaluated point COBYLA returned (its x may
                                       // differ from NLopt's returned x by rounding)
  std::optional<Point> best_feasible;  // tracked here; empty if none was feasible

  bool initial_ok = false;     // the objective succeeded at the initial point
  double initial_value = 0.0;  // f at the initial point (COBYLA's first evaluation)
  int evaluations = 0;
  int failed_evaluations = 0;
  std::string first_failure_status;  // Evaluation::status of the first failure
  std::vector<EvaluationRecord> history;

  // A few lines for logs and reports: status, evaluations, failures, f0 -> f.
  std::string BriefReport() const;
};

// Throws std::invalid_argument with a sentence naming the variable or the option
// when variables are empty or inconsistent or options.Validate() is not "".
Result Minimise(const std::vector<Variable>& variables, const Objective& objective,
                const std::vector<Constraint>& constraints, const Options& options,
                const std::function<void(const Progress&)>& progress = {});

// "NLOPT_XTOL_REACHED" and so on for an nlopt::result value.
std::string ResultCodeName(int nlopt_code);

// A ready-made progress callback on the stream's ProgressBoard (pipeline/common/progress.h):
// on a terminal each optimisation in progress has its own live line
//   "  [ss3_head basic] eval 57  best 0.3412  last 0.3551"
// (parallel ones are shown one under the other), replaced by a permanent line when it
// finishes. When `stream` is not a terminal only that final line is
// written, so logs get one line per optimisation.
std::function<void(const Progress&)> TerminalProgress(std::string label,
                                                      std::FILE* stream = stderr);

}  // namespace smc::opt
