#include "pipeline/periscope/joint_calibration.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "pipeline/common/cpu_clock.h"
#include "pipeline/common/number_text.h"
#include "pipeline/periscope/calibration_refinement.h"
#include "pipeline/optimise/optimiser.h"

namespace smc::periscope {
namespace {

constexpr double kJointInf = std::numeric_limits<double>::infinity();

double JointMismatch(const JointPoint& p, const std::vector<JointTarget>& targets,
                     const JointOptions& j) {
  double sum = 0.0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const ErrorMetrics& m = p.achieved[t];
    if (p.status[t] != "ok" || !std::isfinite(m.mean_depth_ft) || !(m.rms_error_ft > 0.0))
      return kJointInf;
    const double em = (m.mean_depth_ft - targets[t].mean_depth_ft) / j.mean_scale_ft;
    const double er = std::log(m.rms_error_ft / targets[t].rms_ft) / j.rms_log_scale;
    sum += em * em + er * er;
  }
  return sum;
}

bool TargetMet(const ErrorMetrics& m, const JointTarget& t, const CalibrationOptions& o) {
  return std::abs(m.mean_depth_ft - t.mean_depth_ft) <= o.mean_tolerance_ft &&
         std::abs(m.rms_error_ft - t.rms_ft) <= o.rms_tolerance_ft;
}

}  // namespace

std::string JointOptions::Validate() const { return schema::Validate(*this); }

namespace {

void CheckJointInputs(const std::vector<JointTarget>& targets, const CalibrationOptions& o,
                      const JointOptions& j) {
  if (const std::string why = o.Validate(); !why.empty()) throw std::invalid_argument(why);
  if (const std::string why = j.Validate(); !why.empty()) throw std::invalid_argument(why);
  if (targets.empty()) throw std::invalid_argument("CalibrateJointWith: no targets.");
  for (const JointTarget& t : targets)
    if (!(t.rms_ft > 0.0)) throw std::invalid_argument("CalibrateJointWith: a target RMS <= 0.");
}

// Every point the joint search evaluated, in order, and its counts.
struct JointSearch {
  std::vector<JointPoint> path;
  int evaluations = 0, failed_evaluations = 0, iterations = 0;
};

// 1. The coarse grid of CalibrateWith and the start point; 2. COBYLA on (log a, b) from the
// best points (lowest J first, ties by index).
JointSearch SearchJoint(const JointEvaluator& evaluate, const std::vector<JointTarget>& targets,
                        const CalibrationOptions& o, const JointOptions& j) {
  JointSearch s;
  auto eval = [&](double a, double b) -> const JointPoint& {
    JointPoint p = evaluate(WaveScales{a, b});
    p.scales = WaveScales{a, b};
    p.mismatch = JointMismatch(p, targets, j);
    s.failed_evaluations += !std::isfinite(p.mismatch);
    ++s.evaluations;
    s.path.push_back(std::move(p));
    return s.path.back();
  };
  ForCoarseGrid(o, [&](double a, double b) { eval(a, b); });
  eval(o.start.first_order, o.start.suction);
  const double log_a_min = std::log(o.a_min), log_a_max = std::log(o.a_max);
  const double log_a_step = (log_a_max - log_a_min) / (o.a_points - 1);  // the grid's step

  std::vector<std::size_t> order(s.path.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return s.path[x].mismatch < s.path[y].mismatch; });
  std::vector<WaveScales> starts;
  for (int k = 0; k < o.refine_starts && k < static_cast<int>(order.size()); ++k)
    if (std::isfinite(s.path[order[k]].mismatch)) starts.push_back(s.path[order[k]].scales);
  for (const WaveScales& st : starts) {
    ++s.iterations;
    // The suction's step relative to its start (at least 0.25): the mean depth is steep in b, so
    // a step of half a grid cell (b_max / 6) leaves COBYLA in a narrow valley.
    const double b_scale = std::max(0.25, 0.5 * st.suction);
    std::vector<opt::Variable> vars = {
        {"log_first_order_scale", std::log(st.first_order), log_a_step / 2.0, log_a_min, log_a_max},
        {"suction_scale", st.suction, b_scale, 0.0, o.b_max}};
    const opt::Options mo = CalibrationRefinementOptions(o);
    auto objective = [&](const std::vector<double>& x) {
      const JointPoint& p = eval(std::exp(x[0]), x[1]);
      return opt::Evaluation{std::isfinite(p.mismatch), p.mismatch, ""};
    };
    opt::Minimise(vars, objective, {}, mo);
  }
  return s;
}

// 3. The evaluated point of lowest J: res's scales, fits, status and message.
void ReportJoint(const JointSearch& s, const std::vector<JointTarget>& targets, const CalibrationOptions& o,
                 const JointOptions& j, CalibrationResult& res) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < s.path.size(); ++i)
    if (s.path[i].mismatch < s.path[best].mismatch) best = i;
  const JointPoint& bp = s.path[best];
  res.scales = bp.scales;
  res.mismatch = bp.mismatch;
  bool all_met = std::isfinite(bp.mismatch);
  std::ostringstream m;
  m << "Joint calibration: one pair a = " << Num(bp.scales.first_order, 5)
    << ", b = " << Num(bp.scales.suction, 5) << " fitted to " << targets.size()
    << " printed initial designs of this case at once (" << 2 * targets.size()
    << " targets, 2 scales; J = " << Num(bp.mismatch, 4) << ", each target counted in units of "
    << Num(j.mean_scale_ft, 3) << " ft of mean depth and a factor " << Num(std::exp(j.rms_log_scale), 4)
    << " on the RMS).";
  for (std::size_t t = 0; t < targets.size(); ++t) {
    JointFit f;
    f.table = targets[t].table;
    f.target_mean_depth_ft = targets[t].mean_depth_ft;
    f.target_rms_ft = targets[t].rms_ft;
    f.achieved_mean_depth_ft = bp.achieved[t].mean_depth_ft;
    f.achieved_rms_ft = bp.achieved[t].rms_error_ft;
    f.status = bp.status[t];
    all_met = all_met && bp.status[t] == "ok" && TargetMet(bp.achieved[t], targets[t], o);
    m << " Table " << f.table << ": mean depth " << Num(f.achieved_mean_depth_ft, 5) << " ft (printed "
      << Num(f.target_mean_depth_ft, 5) << "), RMS " << Num(f.achieved_rms_ft, 4) << " ft (printed "
      << Num(f.target_rms_ft, 4) << ")" << (f.status == "ok" ? "." : "; " + f.status + ".");
    res.joint.push_back(f);
  }
  res.status = all_met                       ? CalibrationStatus::kTargetsMet
               : std::isfinite(bp.mismatch) ? CalibrationStatus::kTargetsNotMet
                                            : CalibrationStatus::kEverySimulationFailed;
  if (!std::isfinite(bp.mismatch))
    m << " Every one of the " << res.evaluations << " points had a failed run.";
  m << " Grid " << o.a_points << " x " << o.b_points << " (a log-spaced in [" << Num(o.a_min, 4)
    << ", " << Num(o.a_max, 4) << "], b in [0, " << Num(o.b_max, 4) << "]), " << res.iterations
    << " COBYLA refinements; " << res.evaluations << " points, each " << targets.size()
    << " simulations (" << res.failed_evaluations << " points with a failed run).";
  res.message = m.str();
  if (!res.joint.empty()) {
    res.achieved_mean_depth_ft = res.joint.front().achieved_mean_depth_ft;
    res.achieved_rms_about_mean_ft = res.joint.front().achieved_rms_ft;
  }
}

}  // namespace

CalibrationResult CalibrateJointWith(const JointEvaluator& evaluate,
                                     const std::vector<JointTarget>& targets,
                                     const CalibrationOptions& o, const JointOptions& j) {
  CheckJointInputs(targets, o, j);
  const double cpu0 = ThreadCpuSeconds();
  CalibrationResult res;
  res.design = targets.front().design;
  res.target = {targets.front().mean_depth_ft, targets.front().rms_ft};
  res.options = o;
  const JointSearch search = SearchJoint(evaluate, targets, o, j);
  res.evaluations = search.evaluations;
  res.failed_evaluations = search.failed_evaluations;
  res.iterations = search.iterations;
  ReportJoint(search, targets, o, j, res);
  res.cpu_s = ThreadCpuSeconds() - cpu0;
  return res;
}

CalibrationResult CalibrateJoint(const SuboffModel& model, const SeaCase& sea,
                                 const std::vector<JointTarget>& targets, const Protocol& protocol,
                                 const CalibrationOptions& options, const JointOptions& joint) {
  auto evaluate = [&](const WaveScales& scales) {
    SeaCase c = sea;
    c.spec.scales = scales;
    JointPoint p;
    for (const JointTarget& t : targets) {
      const Evaluation e = Evaluate(model, c, t.design, protocol, false);
      p.status.push_back(e.ok() ? "ok" : std::string(ToString(e.status)) + ": " + e.message);
      p.achieved.push_back(Score(e, t.objective));
    }
    return p;
  };
  CalibrationResult r = CalibrateJointWith(evaluate, targets, options, joint);
  r.case_name = sea.spec.name;
  return r;
}

std::string JointCalibrationKey(const SuboffModel& model, const SeaCase& sea,
                                const std::vector<JointTarget>& targets, const Protocol& protocol,
                                const CalibrationOptions& options, const JointOptions& joint) {
  std::string k = "joint";
  if (targets.empty()) return k;
  k += " " + CalibrationKey(model, sea, targets.front().design, protocol,
                            {targets.front().mean_depth_ft, targets.front().rms_ft}, options);
  for (const JointTarget& t : targets)
    k += " | table " + std::to_string(t.table) + " " + DesignKey(t.design) + " " +
         ToString(t.objective) + " " + Num(t.mean_depth_ft, 17) + " " + Num(t.rms_ft, 17);
  return k + " | scales " + Num(joint.mean_scale_ft, 17) + " " + Num(joint.rms_log_scale, 17);
}

}  // namespace smc::periscope
