#include "pipeline/periscope/session_codec.h"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "pipeline/report/json_number.h"
#include "pipeline/periscope/codec_fields.h"

namespace smc::periscope {
namespace {

using Json = nlohmann::json;

#if defined(__x86_64__) && defined(__GLIBCXX__)
// A field added to one of these structs must be added to the codec too (or a stored entry would
// come back with it at its default): the sizes below are those of the fields encoded here
// (GCC, libstdc++, x86-64, the platform of CI). A guard, not a proof: a change that keeps the
// size (a field replaced by one as large) is caught only where the codec names the field.
static_assert(sizeof(CalibrationResult) == 432, "CalibrationResult changed: extend session_codec.cc");
static_assert(sizeof(SharedCalibrationResult) == 96, "SharedCalibrationResult changed: extend session_codec.cc");
static_assert(sizeof(OptimisedDesign) == 2224, "OptimisedDesign changed: extend session_codec.cc");
static_assert(sizeof(CalibrationIterate) == 104, "CalibrationIterate changed: extend session_codec.cc");
static_assert(sizeof(JointFit) == 72, "JointFit changed: extend session_codec.cc");
static_assert(sizeof(CalibrationOptions) == 80, "CalibrationOptions changed: extend session_codec.cc");
static_assert(sizeof(Design) == 144, "Design changed: extend session_codec.cc");
static_assert(sizeof(Evaluation) == 656, "Evaluation changed: extend session_codec.cc");
static_assert(sizeof(TraceEntry) == 96, "TraceEntry changed: extend session_codec.cc");
static_assert(sizeof(opt::Result) == 424, "opt::Result changed: extend session_codec.cc");
static_assert(sizeof(opt::Point) == 80, "opt::Point changed: extend session_codec.cc");
static_assert(sizeof(opt::EvaluationRecord) == 104, "opt::EvaluationRecord changed: extend session_codec.cc");
static_assert(sizeof(opt::Variable) == 80, "opt::Variable changed: extend session_codec.cc");
static_assert(sizeof(ErrorMetrics) == 24, "ErrorMetrics changed: extend session_codec.cc");
static_assert(sizeof(smc::sim::DepthMetrics) == 48, "smc::sim::DepthMetrics changed: extend session_codec.cc");
#endif

using namespace codec_fields;  // At, Num, Int, ..., Numbers, NumVec (codec_fields.h)

// The statuses an entry may hold, from the enum: a calibration any CalibrationStatus, a shared
// calibration any but kUncalibrated (mode none calibrates nothing, so it has no shared fit).
constexpr int kCalibrationStatuses = int(CalibrationStatus::kLast) + 1;
constexpr int kSharedCalibrationStatuses = int(CalibrationStatus::kUncalibrated);
static_assert(CalibrationStatus::kLast == CalibrationStatus::kUncalibrated,
              "a new CalibrationStatus: may a shared calibration have it? (kSharedCalibrationStatuses)");

Json MatrixJson(const Eigen::MatrixXd& m) {
  std::vector<double> data(m.data(), m.data() + m.size());
  return {{"rows", m.rows()}, {"cols", m.cols()}, {"data", Numbers(data)}};
}
Eigen::MatrixXd MatrixOf(const Json& o, const char* name) {
  const Json& j = At(o, name);
  const long long rows = Int(j, "rows"), cols = Int(j, "cols");
  const std::vector<double> data = NumVec(j, "data");
  if (rows < 0 || cols < 0 || data.size() != std::size_t(rows * cols))
    throw BadField(std::string(name) + " does not hold rows x cols numbers");
  Eigen::MatrixXd m(rows, cols);
  for (std::size_t i = 0; i < data.size(); ++i) m.data()[i] = data[i];
  return m;
}
Json Pair(const Eigen::Vector2d& v) { return Numbers({v[0], v[1]}); }
Eigen::Vector2d PairOf(const Json& o, const char* name) {
  const std::vector<double> v = NumVec(o, name);
  if (v.size() != 2) throw BadField(std::string(name) + " is not two numbers");
  return {v[0], v[1]};
}

Json ScalesJson(const WaveScales& s) { return Numbers({s.first_order, s.suction}); }
WaveScales ScalesOf(const Json& o, const char* name) {
  const Eigen::Vector2d v = PairOf(o, name);
  return {v[0], v[1]};
}

Json DesignJson(const Design& d) {
  return {{"scheme", int(d.scheme)}, {"S_lower", MatrixJson(d.S_lower)}, {"eta", Pair(d.eta)},
          {"phi", Pair(d.phi)},      {"log10_Q", Numbers(d.log10_Q)},     {"R_diag", Pair(d.R_diag)},
          {"trim", Numbers({d.trim.heavy_klb, d.trim.shift_aft_klb})},
          {"w_co_rad_s", report::JsonNumber(d.w_co_rad_s)}};
}
Design DesignOf(const Json& o, const char* name) {
  const Json& j = At(o, name);
  Design d;
  d.scheme = Enum<Scheme>(j, "scheme", 6);
  d.S_lower = MatrixOf(j, "S_lower");
  d.eta = PairOf(j, "eta");
  d.phi = PairOf(j, "phi");
  d.log10_Q = NumVec(j, "log10_Q");
  d.R_diag = PairOf(j, "R_diag");
  const Eigen::Vector2d trim = PairOf(j, "trim");
  d.trim = {trim[0], trim[1]};
  d.w_co_rad_s = Num(j, "w_co_rad_s");
  return d;
}

Json OptionsJson(const CalibrationOptions& c) {
  return {{"start", ScalesJson(c.start)},
          {"tolerances_ft", Numbers({c.mean_tolerance_ft, c.rms_tolerance_ft})},
          {"a", Numbers({c.a_min, c.a_max})}, {"a_points", c.a_points},
          {"b_max", report::JsonNumber(c.b_max)}, {"b_points", c.b_points},
          {"refine_starts", c.refine_starts}, {"max_iterations", c.max_iterations}};
}
CalibrationOptions OptionsOf(const Json& o, const char* name) {
  const Json& j = At(o, name);
  CalibrationOptions c;
  c.start = ScalesOf(j, "start");
  const Eigen::Vector2d tol = PairOf(j, "tolerances_ft"), a = PairOf(j, "a");
  c.mean_tolerance_ft = tol[0];
  c.rms_tolerance_ft = tol[1];
  c.a_min = a[0];
  c.a_max = a[1];
  c.a_points = int(Int(j, "a_points"));
  c.b_max = Num(j, "b_max");
  c.b_points = int(Int(j, "b_points"));
  c.refine_starts = int(Int(j, "refine_starts"));
  c.max_iterations = int(Int(j, "max_iterations"));
  return c;
}

Json IterateJson(const CalibrationIterate& i) {
  return {{"scales", ScalesJson(i.scales)},
          {"achieved_ft", Numbers({i.mean_depth_ft, i.rms_about_mean_ft})},
          {"status", i.status}, {"phase", i.phase}, {"mismatch", report::JsonNumber(i.mismatch)}};
}
CalibrationIterate IterateOf(const Json& j) {
  CalibrationIterate i;
  i.scales = ScalesOf(j, "scales");
  const Eigen::Vector2d achieved = PairOf(j, "achieved_ft");
  i.mean_depth_ft = achieved[0];
  i.rms_about_mean_ft = achieved[1];
  i.status = Text(j, "status");
  i.phase = Text(j, "phase");
  i.mismatch = Num(j, "mismatch");
  return i;
}

Json JointFitJson(const JointFit& f) {
  return {{"table", f.table},
          {"target_ft", Numbers({f.target_mean_depth_ft, f.target_rms_ft})},
          {"achieved_ft", Numbers({f.achieved_mean_depth_ft, f.achieved_rms_ft})},
          {"status", f.status}};
}
JointFit JointFitOf(const Json& j) {
  JointFit f;
  f.table = int(Int(j, "table"));
  const Eigen::Vector2d target = PairOf(j, "target_ft"), achieved = PairOf(j, "achieved_ft");
  f.target_mean_depth_ft = target[0];
  f.target_rms_ft = target[1];
  f.achieved_mean_depth_ft = achieved[0];
  f.achieved_rms_ft = achieved[1];
  f.status = Text(j, "status");
  return f;
}

Json CalibrationJson(const CalibrationResult& r) {
  Json path = Json::array(), joint = Json::array();
  for (const CalibrationIterate& i : r.path) path.push_back(IterateJson(i));
  for (const JointFit& f : r.joint) joint.push_back(JointFitJson(f));
  return {{"status", int(r.status)}, {"message", r.message}, {"case_name", r.case_name},
          {"design", DesignJson(r.design)},
          {"target_ft", Numbers({r.target.mean_depth_ft, r.target.rms_about_mean_ft})},
          {"options", OptionsJson(r.options)}, {"scales", ScalesJson(r.scales)},
          {"achieved_ft", Numbers({r.achieved_mean_depth_ft, r.achieved_rms_about_mean_ft})},
          {"mismatch", report::JsonNumber(r.mismatch)}, {"iterations", r.iterations},
          {"evaluations", r.evaluations}, {"failed_evaluations", r.failed_evaluations},
          {"path", path}, {"cpu_s", report::JsonNumber(r.cpu_s)}, {"joint", joint}};
}
CalibrationResult CalibrationOf(const Json& j) {
  CalibrationResult r;
  r.status = Enum<CalibrationStatus>(j, "status", kCalibrationStatuses);
  r.message = Text(j, "message");
  r.case_name = Text(j, "case_name");
  r.design = DesignOf(j, "design");
  const Eigen::Vector2d target = PairOf(j, "target_ft"), achieved = PairOf(j, "achieved_ft");
  r.target = {target[0], target[1]};
  r.options = OptionsOf(j, "options");
  r.scales = ScalesOf(j, "scales");
  r.achieved_mean_depth_ft = achieved[0];
  r.achieved_rms_about_mean_ft = achieved[1];
  r.mismatch = Num(j, "mismatch");
  r.iterations = int(Int(j, "iterations"));
  r.evaluations = int(Int(j, "evaluations"));
  r.failed_evaluations = int(Int(j, "failed_evaluations"));
  for (const Json& i : Array(j, "path")) r.path.push_back(IterateOf(i));
  r.cpu_s = Num(j, "cpu_s");
  for (const Json& f : Array(j, "joint")) r.joint.push_back(JointFitOf(f));
  return r;
}

Json SharedJson(const SharedCalibrationResult& r) {
  Json cases = Json::array();
  for (const CalibrationResult& c : r.cases) cases.push_back(CalibrationJson(c));
  return {{"status", int(r.status)}, {"message", r.message}, {"scales", ScalesJson(r.scales)},
          {"mismatch", report::JsonNumber(r.mismatch)}, {"evaluations", r.evaluations},
          {"failed_evaluations", r.failed_evaluations}, {"cases", cases}};
}
SharedCalibrationResult SharedOf(const Json& j) {
  SharedCalibrationResult r;
  r.status = Enum<CalibrationStatus>(j, "status", kSharedCalibrationStatuses);
  r.message = Text(j, "message");
  r.scales = ScalesOf(j, "scales");
  r.mismatch = Num(j, "mismatch");
  r.evaluations = int(Int(j, "evaluations"));
  r.failed_evaluations = int(Int(j, "failed_evaluations"));
  for (const Json& c : Array(j, "cases")) r.cases.push_back(CalibrationOf(c));
  return r;
}

Json EvaluationJson(const Evaluation& e) {
  Json eig = Json::array();
  for (const Complex& c : e.eigenvalues) eig.push_back(Numbers({c.real(), c.imag()}));
  const sim::DepthMetrics& m = e.metrics;
  return {{"status", int(e.status)}, {"message", e.message}, {"samples_in_window", m.samples},
          {"metrics_ft", Numbers({m.mean_depth_ft, m.rms_about_mean_ft, m.rms_about_command_ft,
                                  m.max_abs_about_mean_ft, m.max_abs_about_command_ft})},
          {"eigenvalues", eig}, {"max_real_eigenvalue", report::JsonNumber(e.max_real_eigenvalue)},
          {"S", MatrixJson(e.S)}, {"K", MatrixJson(e.K)}, {"Ks", MatrixJson(e.Ks)},
          {"feedforward_gain", MatrixJson(e.feedforward_gain)},
          {"extremes", Numbers({e.max_abs_theta_deg, e.max_abs_plane_rad, e.plane_saturation_fraction,
                                e.survived_s})},
          {"steps", e.steps}, {"rhs_evaluations", e.rhs_evaluations},
          {"samples", e.samples ? Json("kept samples are not stored") : Json(nullptr)}};
}
Evaluation EvaluationOf(const Json& o, const char* name) {
  const Json& j = At(o, name);
  Evaluation e;
  e.status = Enum<EvalStatus>(j, "status", 5);
  e.message = Text(j, "message");
  e.metrics.samples = Unsigned(j, "samples_in_window");
  const std::vector<double> m = NumVec(j, "metrics_ft"), x = NumVec(j, "extremes");
  if (m.size() != 5 || x.size() != 4) throw BadField(std::string(name) + ": metrics or extremes of another shape");
  e.metrics.mean_depth_ft = m[0];
  e.metrics.rms_about_mean_ft = m[1];
  e.metrics.rms_about_command_ft = m[2];
  e.metrics.max_abs_about_mean_ft = m[3];
  e.metrics.max_abs_about_command_ft = m[4];
  for (const Json& c : Array(j, "eigenvalues")) {
    const std::vector<double> v = NumbersOf(c, "eigenvalues");
    if (v.size() != 2) throw BadField("an eigenvalue is not two numbers");
    e.eigenvalues.emplace_back(v[0], v[1]);
  }
  e.max_real_eigenvalue = Num(j, "max_real_eigenvalue");
  e.S = MatrixOf(j, "S");
  e.K = MatrixOf(j, "K");
  e.Ks = MatrixOf(j, "Ks");
  e.feedforward_gain = MatrixOf(j, "feedforward_gain");
  e.max_abs_theta_deg = x[0];
  e.max_abs_plane_rad = x[1];
  e.plane_saturation_fraction = x[2];
  e.survived_s = x[3];
  e.steps = long(Int(j, "steps"));
  e.rhs_evaluations = long(Int(j, "rhs_evaluations"));
  if (!At(j, "samples").is_null()) throw BadField("an evaluation with samples is not stored");
  return e;
}

Json Optional(const std::optional<double>& v) { return v ? report::JsonNumber(*v) : Json("none"); }
std::optional<double> OptionalOf(const Json& o, const char* name) {
  const Json& j = At(o, name);
  if (j.is_string() && j.get<std::string>() == "none") return std::nullopt;
  return Num(o, name);
}

Json VariableJson(const opt::Variable& v) {
  return {{"name", v.name}, {"initial", report::JsonNumber(v.initial)},
          {"scale", report::JsonNumber(v.scale)}, {"lower", Optional(v.lower)}, {"upper", Optional(v.upper)}};
}
opt::Variable VariableOf(const Json& j) {
  return {Text(j, "name"), Num(j, "initial"), Num(j, "scale"), OptionalOf(j, "lower"), OptionalOf(j, "upper")};
}

Json PointJson(const opt::Point& p) {
  return {{"x", Numbers(p.x)}, {"ok", p.ok}, {"value", report::JsonNumber(p.value)},
          {"constraints", Numbers(p.constraints)},
          {"max_constraint", report::JsonNumber(p.max_constraint)}, {"feasible", p.feasible}};
}
opt::Point PointOf(const Json& j) {
  return {NumVec(j, "x"), Bool(j, "ok"), Num(j, "value"), NumVec(j, "constraints"),
          Num(j, "max_constraint"), Bool(j, "feasible")};
}

Json RecordJson(const opt::EvaluationRecord& r) {
  return {{"x", Numbers(r.x)}, {"ok", r.ok}, {"value", report::JsonNumber(r.value)},
          {"status", r.status}, {"constraints", Numbers(r.constraints)}, {"feasible", r.feasible}};
}
opt::EvaluationRecord RecordOf(const Json& j) {
  return {NumVec(j, "x"), Bool(j, "ok"), Num(j, "value"), Text(j, "status"), NumVec(j, "constraints"),
          Bool(j, "feasible")};
}

Json ResultJson(const opt::Result& r) {
  Json history = Json::array();
  for (const opt::EvaluationRecord& h : r.history) history.push_back(RecordJson(h));
  return {{"status", int(r.status)}, {"message", r.message}, {"nlopt_code", r.nlopt_code},
          {"nlopt_status", r.nlopt_status}, {"x", Numbers(r.x)}, {"value", report::JsonNumber(r.value)},
          {"constraints", Numbers(r.constraints)}, {"feasible", r.feasible}, {"chosen", r.chosen},
          {"nlopt_point", PointJson(r.nlopt_point)},
          {"best_feasible", r.best_feasible ? PointJson(*r.best_feasible) : Json(nullptr)},
          {"initial_ok", r.initial_ok}, {"initial_value", report::JsonNumber(r.initial_value)},
          {"evaluations", r.evaluations}, {"failed_evaluations", r.failed_evaluations},
          {"first_failure_status", r.first_failure_status}, {"history", history}};
}
opt::Result ResultOf(const Json& o, const char* name) {
  const Json& j = At(o, name);
  opt::Result r;
  r.status = Enum<opt::OptimiserStatus>(j, "status", 4);
  r.message = Text(j, "message");
  r.nlopt_code = int(Int(j, "nlopt_code"));
  r.nlopt_status = Text(j, "nlopt_status");
  r.x = NumVec(j, "x");
  r.value = Num(j, "value");
  r.constraints = NumVec(j, "constraints");
  r.feasible = Bool(j, "feasible");
  r.chosen = Text(j, "chosen");
  r.nlopt_point = PointOf(At(j, "nlopt_point"));
  if (!At(j, "best_feasible").is_null()) r.best_feasible = PointOf(At(j, "best_feasible"));
  r.initial_ok = Bool(j, "initial_ok");
  r.initial_value = Num(j, "initial_value");
  r.evaluations = int(Int(j, "evaluations"));
  r.failed_evaluations = int(Int(j, "failed_evaluations"));
  r.first_failure_status = Text(j, "first_failure_status");
  for (const Json& h : Array(j, "history")) r.history.push_back(RecordOf(h));
  return r;
}

Json TraceJson(const TraceEntry& t) {
  return {{"index", t.index}, {"seed", t.seed}, {"x", Numbers(t.x)}, {"ok", t.ok}, {"feasible", t.feasible},
          {"rms_error_ft", report::JsonNumber(t.rms_error_ft)},
          {"mean_depth_ft", report::JsonNumber(t.mean_depth_ft)}, {"status", t.status}};
}
TraceEntry TraceOf(const Json& j) {
  return {int(Int(j, "index")), Unsigned(j, "seed"), NumVec(j, "x"), Bool(j, "ok"), Bool(j, "feasible"),
          Num(j, "rms_error_ft"), Num(j, "mean_depth_ft"), Text(j, "status")};
}

Json OptimumJson(const OptimisedDesign& d) {
  Json variables = Json::array(), trace = Json::array();
  for (const opt::Variable& v : d.variables) variables.push_back(VariableJson(v));
  for (const TraceEntry& t : d.trace) trace.push_back(TraceJson(t));
  return {{"case_name", d.case_name}, {"scheme", int(d.scheme)}, {"variables", variables},
          {"optimiser", ResultJson(d.optimiser)}, {"initial", DesignJson(d.initial)},
          {"optimised", DesignJson(d.optimised)}, {"initial_report", EvaluationJson(d.initial_report)},
          {"optimised_report", EvaluationJson(d.optimised_report)},
          {"initial_metrics", MetricsJson(d.initial_metrics)},
          {"optimised_metrics", MetricsJson(d.optimised_metrics)}, {"constraint_met", d.constraint_met},
          {"flag", d.flag}, {"sea_per_evaluation", int(d.sea_per_evaluation)}, {"trace", trace},
          {"best_seen", d.best_seen}};
}
OptimisedDesign OptimumOf(const Json& j) {
  OptimisedDesign d;
  d.case_name = Text(j, "case_name");
  d.scheme = Enum<Scheme>(j, "scheme", 6);
  for (const Json& v : Array(j, "variables")) d.variables.push_back(VariableOf(v));
  d.optimiser = ResultOf(j, "optimiser");
  d.initial = DesignOf(j, "initial");
  d.optimised = DesignOf(j, "optimised");
  d.initial_report = EvaluationOf(j, "initial_report");
  d.optimised_report = EvaluationOf(j, "optimised_report");
  d.initial_metrics = MetricsOf(j, "initial_metrics");
  d.optimised_metrics = MetricsOf(j, "optimised_metrics");
  d.constraint_met = Bool(j, "constraint_met");
  d.flag = Text(j, "flag");
  d.sea_per_evaluation = Enum<SeaPerEvaluation>(j, "sea_per_evaluation", 2);
  for (const Json& t : Array(j, "trace")) d.trace.push_back(TraceOf(t));
  d.best_seen = int(Int(j, "best_seen"));
  return d;
}

}  // namespace

std::string EncodeCalibration(const CalibrationResult& r) { return CalibrationJson(r).dump(); }
std::optional<CalibrationResult> DecodeCalibration(const std::string& text, std::string* why) {
  return Decode<CalibrationResult>(text, why, CalibrationOf);
}

std::string EncodeSharedCalibration(const SharedCalibrationResult& r) { return SharedJson(r).dump(); }
std::optional<SharedCalibrationResult> DecodeSharedCalibration(const std::string& text, std::string* why) {
  return Decode<SharedCalibrationResult>(text, why, SharedOf);
}

std::string EncodeOptimisedDesign(const OptimisedDesign& r) { return OptimumJson(r).dump(); }
std::optional<OptimisedDesign> DecodeOptimisedDesign(const std::string& text, std::string* why) {
  return Decode<OptimisedDesign>(text, why, OptimumOf);
}

}  // namespace smc::periscope
