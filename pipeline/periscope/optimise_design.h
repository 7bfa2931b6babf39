#pragma once
// The optimisation of one design in one sea case (Tables 15-18, docs/periscope_depth.md): the
// glue between evaluate.h (one nonlinear simulation scores one design) and the generic
// optimiser (pipeline/optimise/optimiser.h, NLopt COBYLA in place of MATLAB's CONSTR).
//
// Problem (Eq. 220-221 basic, 228-229 feedforward, 233-234 integral)
//   minimise    J(x) = RMS depth error over the evaluation window of the nonlinear run
//                 kRmsAboutMean:    sqrt(mean (z - mean z)^2)   (Table 15, Eq. 220)
//                 kRmsAboutCommand: sqrt(mean (z - z_cmd)^2)    (Tables 16-17, Eq. 228, 233)
//   subject to  max real(eig(A22 - A21 S2^T)) - E <= 0   (sliding surface, Eq. 221, 229, 234)
//               max real(eig(A + B K)) - E <= 0          (full state, Chapter IV rebuilt)
//   over x = VariableNames(scheme) (evaluate.h):
//     sliding mode: the theta and z rows of S (and zI, integral), eta1, eta2, H, F (+ w_co);
//                   K and Ks follow from S (Eq. 129, 149);
//     full state:   log10 of the Q diagonal, H, F (+ w_co); K from the LQR.
//   The RMS (not the mean square) is minimised: same minimiser, better conditioned.
//
// Scales (the optimiser works on (x - x0) / scale, optimiser.h) and bounds
//   S row theta:  0.25 max(|x0|, 0.05)        S row z:  0.25 max(|x0|, 0.01)
//   S row zI:     0.25 max(|x0|, 0.001)       eta:      0.01, in [0.001, 0.5]
//   H, F:         1 klb, H in [0, 40], F in [-10, 10]
//   w_co:         0.05 rad/s, in [0.02, 2]    log10 Q:  0.5, in [-4, 6]
//
// A design that fails (surface singular, simulation diverges, leaves the envelope) is a
// penalised point (smc::opt::Evaluation ok = false), never an exception; the penalty is graded
// by the fraction of the search horizon it did not survive (failure_severity = 1 -
// survived_s / t_end_s, optimiser.h), so that from a diverging start COBYLA can move towards
// designs that last longer. The best design is
// evaluated again at the reporting protocol (which may use a tighter rtol than the search).
//
// Thread safety: OptimiseDesign is a pure function of its inputs (the wave field is shared
// and immutable), so optimisations of different cases may run in parallel and give the same
// numbers as one after another. periscope::Session (session.h) keeps each optimisation keyed by
// a string of every input (ModelKey, OptimisationKey), so the report jobs of one command
// compute each optimisation once (calibrations likewise).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/optimise/optimiser.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/evaluate.h"

namespace smc::periscope {

enum class ObjectiveKind { kRmsAboutMean, kRmsAboutCommand };
const char* ToString(ObjectiveKind kind);  // rms_about_mean | rms_about_command

// Protocol of the search (docs/periscope_depth.md): which realisation of the sea each evaluation meets.
//   kFixed   every evaluation in the case's one realisation (the search is deterministic);
//   kRedraw  evaluation k (0-based, in the order the optimiser asks) in the realisation with
//            seed EvaluationSeed(s, k), s the seed of the case as given, the same N, band and
//            calibrated scales: evaluation 0, the initial design, meets the case's own
//            realisation, every later one a fresh draw. The objective is then noisy, and the
//            reported optimum is the best evaluation seen (selection on a noisy objective).
// The replicates of item 4 give each search its own stream: they hand in the case with its own
// seed s (ReplicateSeed), so both protocols depend only on (s, k).
enum class SeaPerEvaluation { kFixed, kRedraw };
const char* ToString(SeaPerEvaluation p);  // fixed | redraw

// Seed of evaluation k of a search whose stream seed is s: s itself for k = 0, otherwise a
// splitmix64 mix of (s, k) (independent of the s + j * stride seeds of the realisation spread).
std::uint64_t EvaluationSeed(std::uint64_t stream_seed, int evaluation);

// One evaluation of a search (docs/periscope_depth.md), in the order the optimiser asked for it.
struct TraceEntry {
  int index = 0;
  std::uint64_t seed = 0;          // realisation it ran in
  std::vector<double> x;           // the design variables (VariableNames order)
  bool ok = false;                 // the simulation succeeded
  bool feasible = false;           // ok and the constraint met
  double rms_error_ft = 0.0;       // the objective (NaN when !ok)
  double mean_depth_ft = 0.0;      // NaN when !ok
  std::string status;              // "ok" or why it failed
};

struct OptimisationSetup {
  ObjectiveKind objective = ObjectiveKind::kRmsAboutMean;
  double max_real_eigenvalue = -0.01;  // E of the constraint (< E)
  Protocol search;                     // each evaluation inside the loop
  Protocol reporting;                  // the initial and the best design, reported
  opt::Options options;                // options.algorithm: COBYLA or SLSQP (optimiser.h)
  SeaPerEvaluation sea_per_evaluation = SeaPerEvaluation::kFixed;
  // Progress label ("table15 ss3_head smc_basic"); empty: no progress line. Not in the key.
  std::string label;

  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON. In a
  // scenario the optimiser's options sit in the same map (`optimisation`), `algorithm` as
  // `optimiser`.
  static constexpr const char* kSchemaName = "OptimisationSetup";
  template <class Archive>
  void Serialize(Archive* a) {
    a->Choice("objective", &objective,
              {{ObjectiveKind::kRmsAboutMean, "rms_about_mean"}, {ObjectiveKind::kRmsAboutCommand, "rms_about_command"}});
    a->Visit("max_real_eigenvalue", &max_real_eigenvalue,
             schema::Check([&] { return std::isfinite(max_real_eigenvalue); }, "a finite bound E on max Re(eig)"));
    a->Visit("search_protocol", &search);
    a->Visit("reporting_protocol", &reporting);
    a->Visit("options", &options, schema::kInline);
    a->Choice("sea_per_evaluation", &sea_per_evaluation,
              {{SeaPerEvaluation::kFixed, "fixed"}, {SeaPerEvaluation::kRedraw, "redraw"}});
    a->Visit("label", &label, schema::kNotInKey | schema::kDerived);
  }
};

// The three numbers of Tables 15-17 for one evaluation, about the mean (kRmsAboutMean) or
// about the command (kRmsAboutCommand); NaN when the evaluation failed.
struct ErrorMetrics {
  double mean_depth_ft = 0.0;
  double rms_error_ft = 0.0;
  double max_error_ft = 0.0;
};
ErrorMetrics Score(const Evaluation& e, ObjectiveKind kind);

struct OptimisedDesign {
  std::string case_name;
  Scheme scheme = Scheme::kSmcBasic;
  std::vector<opt::Variable> variables;  // names, initial values, scales, bounds
  opt::Result optimiser;                 // status string, evaluations, history
  Design initial, optimised;
  Evaluation initial_report, optimised_report;  // at the reporting protocol
  ErrorMetrics initial_metrics, optimised_metrics;
  // The optimised design at the reporting protocol meets max Re eig < E; when it does not
  // (or no evaluated point was feasible) `flag` says so in a sentence.
  bool constraint_met = false;
  std::string flag;
  SeaPerEvaluation sea_per_evaluation = SeaPerEvaluation::kFixed;
  std::vector<TraceEntry> trace;  // every evaluation of the search
  int best_seen = -1;             // index of the feasible evaluation of lowest RMS, -1 if none
};

// The optimiser's variables for `initial` (scales and bounds as above).
std::vector<opt::Variable> DesignVariables(const Design& initial);

// Throws std::invalid_argument when a protocol or the options are invalid.
OptimisedDesign OptimiseDesign(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                               const OptimisationSetup& setup);

// Cache keys: every input of a protocol and a case (schema::Key of their field lists; the case's
// also whether it has a wave field) and a design, as text (numbers to 17 digits).
std::string ProtocolKey(const Protocol& protocol);
std::string CaseKey(const SeaCase& sea);
std::string DesignKey(const Design& design);

// Every input but the model that determines the result, as text (numbers to 17 digits; the
// setup's schema::Key, which leaves setup.label out). Session::Optimisation prefixes ModelKey.
std::string OptimisationKey(const SeaCase& sea, const Design& initial, const OptimisationSetup& setup);
// How a report calibrates one case (Session::CalibrationOf, session.h).
// A case calibrated together with the others (CalibrationMode::kShared).
struct CalibrationPeer {
  Case spec;
  Design design;
  CalibrationTarget target;
};
// The weights and targets of a joint calibration (joint_calibration.h; issue 20).
struct JointOptions {
  double mean_scale_ft = 0.5;         // > 0
  double rms_log_scale = 0.22314355;  // ln 1.25, > 0
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): `calibration.joint` of a table scenario.
  static constexpr const char* kSchemaName = "JointOptions";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("mean_scale_ft", &mean_scale_ft,
             Check([&] { return mean_scale_ft > 0.0 && std::isfinite(mean_scale_ft); },
                   "a finite mean-depth scale in ft > 0"));
    a->Visit("rms_log_scale", &rms_log_scale,
             Check([&] { return rms_log_scale > 0.0 && std::isfinite(rms_log_scale); },
                   "a finite scale of ln(RMS) > 0"));
  }
};

// One printed initial design of a case and what it must meet.
struct JointTarget {
  int table = 15;  // 15, 16 or 17: which printed table the design and numbers come from
  Design design;
  ObjectiveKind objective = ObjectiveKind::kRmsAboutMean;
  double mean_depth_ft = 0.0;
  double rms_ft = 0.0;  // > 0
};

struct CaseCalibration {
  Design design;  // Table 15 initial design of the case
  CalibrationTarget target;
  Protocol protocol;
  CalibrationOptions options;
  CalibrationMode mode = CalibrationMode::kPerCase;  // calibration.h
  std::vector<CalibrationPeer> peers;  // kShared: every case of the fit, this one included
  // kJoint: the printed initial designs the case's pair is fitted to (Tables 15-17, or the
  // tables of a cross-validation fold), the first being Table 15's, and their weights.
  std::vector<JointTarget> joint_targets;
  JointOptions joint_options;
};
}  // namespace smc::periscope
