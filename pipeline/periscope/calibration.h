#pragma once
// The one calibration docs/rebuilt.md allows: per case, the wave-force scales
// (a = first_order_scale, b = suction_scale) are chosen so that the INITIAL basic sliding mode
// controller of Table 15 (its printed S, eta, H/F for the case, declared in the scenario) meets
// the printed mean depth and RMS depth error about that mean. Every other number of Tables 15-18
// is then a prediction.
//
// Unknowns and physical range: a > 0 (first-order force), b >= 0 (the second-order mean force
// is suction, upward: a negative scale would turn it into a downward push, which is not allowed).
//
// Mismatch (normalised by the tolerances, so each target counts in units of "one tolerance"):
//   J(a, b) = ((mean(a, b) - mean*) / tol_mean)^2 + ((rms(a, b) - rms*) / tol_rms)^2,
// each evaluation a full simulation of the initial design (Evaluate with the given protocol).
// Converged when |mean - mean*| <= tol_mean and |rms - rms*| <= tol_rms at the chosen point.
//
// Why not Newton: the basic MIMO law saturates the planes bang-bang in waves, so rms(a, b) is
// rough (ss3_head, b = 0: 1.32, 0.99, 1.42 ft at a = 5, 6, 7) and mean(b) is not monotonic;
// finite-difference Jacobians then point anywhere. Method (deterministic, no random restarts):
//   1. Coarse grid: a on a log grid [a_min, a_max] (a_points), b on [0, b_max] (b_points,
//      b = 0 included, spacing quadratic so that small suction is resolved), plus `start`.
//   2. The refine_starts best grid points by J (ties: the lower index) are refined with
//      smc::opt::Minimise (NLopt COBYLA) on (log a, b) with bounds a in [a_min, a_max],
//      b in [0, b_max], scales half a grid step, minimising J subject to the tolerance box
//      |mean - mean*| <= tol_mean, |rms - rms*| <= tol_rms as four linear constraints in the
//      normalised errors (COBYLA's linear models of them give Newton-like steps; J alone
//      converges slowly on an ill-conditioned pair); at most max_iterations evaluations each,
//      and the search ends at the first point inside the box. COBYLA is deterministic, so the
//      whole calibration is.
//   3. The result is the evaluated point of lowest J (grid or refinement).
// A failed simulation (e.g. the boat broaches at a large a) is a penalised point, never chosen.
//
// When the targets are not met (status != kTargetsMet) the result still carries the best point and
// its achieved values, and `message` says which target is out of reach and why, from what the
// evaluated points show: the mean depth outside the range any evaluated (a, b >= 0) gives, the
// RMS outside its range, or both reachable alone but not together (the RMS where the mean fits).
//
// Cost: (a_points * b_points + 1 + refine_starts * max_iterations) simulations at most; with the
// defaults (10 x 4 + 1 + 2 x 15 = 71) some 0.4-0.9 s of CPU per case at N = 32, 400 s. The
// calibration is a pure function of its inputs: periscope::Session (session.h) computes it once
// per session.
#include <functional>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/evaluate.h"

namespace smc::periscope {

struct CalibrationTarget {
  double mean_depth_ft = 0.0;      // printed mean depth of the initial design
  double rms_about_mean_ft = 0.0;  // printed RMS error (about the mean, Table 15)

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON.
  static constexpr const char* kSchemaName = "CalibrationTarget";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("mean_depth_ft", &mean_depth_ft,
             Check([&] { return mean_depth_ft > 0.0 && std::isfinite(mean_depth_ft); }, "a positive mean depth in ft"));
    a->Visit("rms_about_mean_ft", &rms_about_mean_ft,
             Check([&] { return rms_about_mean_ft > 0.0 && std::isfinite(rms_about_mean_ft); }, "a positive RMS in ft"));
  }
};

struct CalibrationOptions {
  WaveScales start{1.0, 1.0};  // one more point evaluated with the grid (e.g. a known answer)
  double mean_tolerance_ft = 0.005;  // half the last printed digit
  double rms_tolerance_ft = 0.005;
  // Coarse grid (step 1).
  double a_min = 0.25, a_max = 16.0;  // first-order scale, log-spaced, 0 < a_min < a_max
  int a_points = 10;                 // >= 2
  double b_max = 32.0;               // suction scale on [0, b_max], b_max > 0
  int b_points = 4;                  // >= 2: b_j = b_max (j / (b_points - 1))^2
  // Local refinement (step 2).
  int refine_starts = 2;   // best grid points refined, >= 0
  int max_iterations = 15;  // COBYLA evaluations per refinement, >= 1

  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON. In a
  // scenario the grid and the number of refinements are the map `search`; `start` is set by
  // the scenario's parser (not a key).
  static constexpr const char* kSchemaName = "CalibrationOptions";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
    a->Visit("mean_tolerance_ft", &mean_tolerance_ft,
             Check([&] { return positive(mean_tolerance_ft); }, "a positive tolerance in ft"));
    a->Visit("rms_tolerance_ft", &rms_tolerance_ft,
             Check([&] { return positive(rms_tolerance_ft); }, "a positive tolerance in ft"));
    a->Group("search", [&](auto* g) {
      g->Visit("a_min", &a_min, Check([&] { return positive(a_min); }, "a positive first-order scale"));
      g->Visit("a_max", &a_max,
               Check([&] { return a_max > a_min && std::isfinite(a_max); }, "a finite first-order scale > a_min"));
      g->Visit("a_points", &a_points, Check([&] { return a_points >= 2; }, "an integer >= 2"));
      g->Visit("b_max", &b_max, Check([&] { return positive(b_max); }, "a positive suction scale"));
      g->Visit("b_points", &b_points, Check([&] { return b_points >= 2; }, "an integer >= 2"));
      g->Visit("refine_starts", &refine_starts, Check([&] { return refine_starts >= 0; }, "an integer >= 0"));
    });
    a->Visit("max_iterations", &max_iterations, Check([&] { return max_iterations >= 1; }, "an integer >= 1"));
    a->Visit("start", &start, schema::kDerived,
             Check([&] { return start.first_order >= a_min && start.first_order <= a_max &&
                                start.suction >= 0.0 && start.suction <= b_max; },
                   "a point inside the search box [a_min, a_max] x [0, b_max]"));
  }
};

struct CalibrationIterate {
  WaveScales scales;
  double mean_depth_ft = 0.0, rms_about_mean_ft = 0.0;  // NaN when the evaluation failed
  std::string status;  // "ok", or the evaluation status and message
  std::string phase;   // "grid", "start" or "refine <k>"
  double mismatch = 0.0;  // J (failure_penalty-like +inf when failed)
};

// How a calibration ended (the status shape of docs/conventions.md: a code, a message, ok()).
enum class CalibrationStatus {
  kTargetsMet,             // both targets met within tolerance at `scales` ("converged")
  kTargetsNotMet,          // the best point misses a target; the message says which and why
  kEverySimulationFailed,  // no evaluated point simulated (the message names the first failure)
  kUncalibrated,           // mode none: no fit was asked for; unit scales, and the run simulated
  kLast = kUncalibrated,   // the last of them (the result store decodes 0..kLast: session_codec.cc)
};
// targets_met | targets_not_met | every_simulation_failed | uncalibrated
const char* ToString(CalibrationStatus status);

// One target of a joint calibration (joint_calibration.h) at the chosen scales.
struct JointFit {
  int table = 15;  // the printed table of the design
  double target_mean_depth_ft = 0.0, target_rms_ft = 0.0;
  double achieved_mean_depth_ft = 0.0, achieved_rms_ft = 0.0;  // NaN when the run failed
  std::string status;  // "ok" or why not
};

struct CalibrationResult {
  CalibrationStatus status = CalibrationStatus::kTargetsNotMet;
  std::string message;  // sentences: what was found; when !ok(), which target is out of reach
                        // and why
  bool ok() const { return status == CalibrationStatus::kTargetsMet; }
  // A fit was asked for and missed (a target or every simulation): what stderr notes and
  // `--strict` exits 1 on. An uncalibrated sea (mode none) has not failed.
  bool failed() const { return !ok() && status != CalibrationStatus::kUncalibrated; }
  // "converged; <message>", "NOT converged; <message>" or "uncalibrated; <message>" (the
  // reports' sea lines).
  std::string BriefReport() const;
  std::string case_name;
  Design design;  // the initial design calibrated against
  CalibrationTarget target;
  CalibrationOptions options;
  WaveScales scales;  // the best point found (lowest J), also when !ok()
  double achieved_mean_depth_ft = 0.0, achieved_rms_about_mean_ft = 0.0;
  double mismatch = 0.0;  // J at scales
  int iterations = 0;     // local refinements run
  int evaluations = 0;    // simulations in all (grid, start, refinements)
  int failed_evaluations = 0;
  std::vector<CalibrationIterate> path;  // every evaluated point, in order
  double cpu_s = 0.0;  // process CPU time of the calibration (provenance, not a result)
  std::vector<JointFit> joint;  // mode joint: every target at `scales`; empty otherwise
};

// Calibration modes (docs/periscope_depth.md), so that a claim across cases compares seas, not fits:
//   kPerCase  each case its own (a, b), as above (the default);
//   kShared   one pair (a, b) for every case at once: the same grid and COBYLA refinement on
//             J_shared(a, b) = sum over cases of J_c(a, b) (each J_c as above; no tolerance box),
//             converged when every case meets both its targets at the chosen pair;
//   kNone     a = b = 1: the rebuilt wave physics alone, not fitted to anything.
//   kJoint    per case one pair fitted to the initial designs of Tables 15, 16 and 17 of the case
//             together (joint_calibration.h; issue 20).
enum class CalibrationMode { kPerCase, kShared, kNone, kJoint };
const char* ToString(CalibrationMode mode);  // per_case | shared | none | joint

// One simulation of the initial design at the given scales: the dependency the algorithm sees
// (tests inject a closed-form landscape). Must be deterministic.
using CalibrationEvaluator = std::function<CalibrationIterate(const WaveScales& scales)>;

// The algorithm above on any evaluator. Throws std::invalid_argument when options are invalid.
CalibrationResult CalibrateWith(const CalibrationEvaluator& evaluate,
                                const CalibrationTarget& target,
                                const CalibrationOptions& options = {});

// sea.spec.scales is ignored (the scales are the unknowns); sea.field must be set.
CalibrationResult Calibrate(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                            const Protocol& protocol, const CalibrationTarget& target,
                            const CalibrationOptions& options = {});

// The model's numbers as text (17 digits; its name and file path left out): the content key of
// every entry of a Session (session.h) that depends on the model.
std::string ModelKey(const SuboffModel& model);

// The inputs that determine a calibration, as text (ModelKey, case, realisation, design,
// protocol, target, options; numbers to 17 digits): the key of Session::Calibration.
std::string CalibrationKey(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                           const Protocol& protocol, const CalibrationTarget& target,
                           const CalibrationOptions& options);

// kShared on any evaluators (one per case, with its target; names for the messages). The result
// holds the shared scales and, per case, what they achieve: `cases[c]` is a CalibrationResult of
// that case at the shared point (ok() = that case meets both targets there; path empty).
struct SharedCalibrationResult {
  CalibrationStatus status = CalibrationStatus::kTargetsNotMet;  // kTargetsMet: every case meets
  std::string message;                                            // its targets at `scales`
  bool ok() const { return status == CalibrationStatus::kTargetsMet; }
  WaveScales scales;
  double mismatch = 0.0;  // J_shared at scales
  int evaluations = 0;    // points (a, b) evaluated, each a simulation of every case
  int failed_evaluations = 0;
  std::vector<CalibrationResult> cases;
};
SharedCalibrationResult CalibrateSharedWith(const std::vector<CalibrationEvaluator>& evaluators,
                                            const std::vector<CalibrationTarget>& targets,
                                            const std::vector<std::string>& names,
                                            const CalibrationOptions& options = {});

// One case of a shared calibration: its sea (field set), initial design and targets.
struct SharedCalibrationMember {
  SeaCase sea;
  Design design;
  CalibrationTarget target;
};
// CalibrateSharedWith on the simulations of the members (Session::SharedCalibration keeps it).
SharedCalibrationResult CalibrateShared(const SuboffModel& model,
                                        const std::vector<SharedCalibrationMember>& members,
                                        const Protocol& protocol, const CalibrationOptions& options = {});

// kNone: the case at a = b = 1, its initial design evaluated once to say what the rebuilt physics
// gives against the targets (ok() = both met, which is not asked); Session::Uncalibrated.
CalibrationResult Uncalibrated(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                               const Protocol& protocol, const CalibrationTarget& target,
                               const CalibrationOptions& options = {});

}  // namespace smc::periscope
