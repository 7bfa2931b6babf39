#include "pipeline/periscope/calibration.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "pipeline/optimise/optimiser.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/common/cpu_clock.h"
#include "pipeline/common/number_text.h"
#include "pipeline/periscope/calibration_refinement.h"

namespace smc::periscope {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();


// Thrown by the refinement objective at the first point meeting both tolerances: it ends the
// COBYLA run (Minimise rethrows an objective's exception unchanged) without more simulations.
struct TargetsMet {};

// Why the best point misses the targets, from what the evaluated points show (see header).
std::string WhyNotMet(const std::vector<CalibrationIterate>& path, const CalibrationIterate& best,
                      const CalibrationTarget& t, const CalibrationOptions& o) {
  double m_lo = kInf, m_hi = -kInf, r_lo = kInf, r_hi = -kInf;
  for (const auto& p : path) {
    if (p.status != "ok") continue;
    m_lo = std::min(m_lo, p.mean_depth_ft);
    m_hi = std::max(m_hi, p.mean_depth_ft);
    r_lo = std::min(r_lo, p.rms_about_mean_ft);
    r_hi = std::max(r_hi, p.rms_about_mean_ft);
  }
  const std::string range = "a in [" + Num(o.a_min, 4) + ", " + Num(o.a_max, 4) + "], b in [0, " +
                            Num(o.b_max, 4) + "]";
  std::ostringstream s;
  s << "Not converged: at the best point a = " << Num(best.scales.first_order, 4)
    << ", b = " << Num(best.scales.suction, 4) << " the mean depth is "
    << Num(best.mean_depth_ft, 5) << " ft (target " << Num(t.mean_depth_ft, 5) << " +- "
    << Num(o.mean_tolerance_ft, 4) << ") and the RMS " << Num(best.rms_about_mean_ft, 4)
    << " ft (target " << Num(t.rms_about_mean_ft, 4) << " +- " << Num(o.rms_tolerance_ft, 4)
    << "). ";
  const bool mean_out = t.mean_depth_ft < m_lo - o.mean_tolerance_ft ||
                        t.mean_depth_ft > m_hi + o.mean_tolerance_ft;
  const bool rms_out = t.rms_about_mean_ft < r_lo - o.rms_tolerance_ft ||
                       t.rms_about_mean_ft > r_hi + o.rms_tolerance_ft;
  if (best.scales.suction <= 1e-3 * o.b_max) {
    s << "The best point lies on the physical bound b = 0: the search pressed towards b < 0, "
         "a downward mean (suction) force, which is not allowed. ";
  }
  if (mean_out) {
    s << "The mean depth target " << Num(t.mean_depth_ft, 5) << " ft is out of reach: the "
      << "evaluated points (" << range << ") give means from " << Num(m_lo, 5) << " to "
      << Num(m_hi, 5) << " ft; "
      << (t.mean_depth_ft > m_hi
              ? "it needs a deeper mean, i.e. more downward force than any b >= 0 gives (a "
                "negative suction scale, which is not physical). "
              : "it needs a shallower mean, i.e. more upward force than any b <= b_max gives "
                "without the boat leaving its envelope. ");
  }
  if (rms_out) {
    s << "The RMS target " << Num(t.rms_about_mean_ft, 4) << " ft is out of reach: the "
      << "evaluated points give RMS from " << Num(r_lo, 4) << " to " << Num(r_hi, 4) << " ft. ";
  }
  if (!mean_out && !rms_out) {
    // Both reachable alone: what RMS do the points nearest the mean target have?
    std::vector<const CalibrationIterate*> near;
    for (const auto& p : path)
      if (p.status == "ok") near.push_back(&p);
    std::stable_sort(near.begin(), near.end(), [&](const auto* x, const auto* y) {
      return std::abs(x->mean_depth_ft - t.mean_depth_ft) < std::abs(y->mean_depth_ft - t.mean_depth_ft);
    });
    near.resize(std::min<std::size_t>(near.size(), 5));
    double lo = kInf, hi = -kInf, off = 0.0;
    for (const auto* p : near) {
      lo = std::min(lo, p->rms_about_mean_ft);
      hi = std::max(hi, p->rms_about_mean_ft);
      off = std::max(off, std::abs(p->mean_depth_ft - t.mean_depth_ft));
    }
    s << "Each target is reachable alone but not together: the " << near.size()
      << " evaluated points nearest the mean target (within " << Num(off, 3)
      << " ft of it) have RMS from " << Num(lo, 4) << " to " << Num(hi, 4) << " ft"
      << (t.rms_about_mean_ft < lo || t.rms_about_mean_ft > hi
              ? ", which excludes the RMS target: wherever the search looked (b >= 0) the "
                "rebuilt sea does not give this mean and this RMS at once."
              : "; the RMS target lies inside, so the search may have missed it on a rough "
                "landscape (more grid points or refinements may find it).");
  }
  return s.str();
}


}  // namespace

std::string CalibrationOptions::Validate() const { return schema::Validate(*this); }

opt::Options CalibrationRefinementOptions(const CalibrationOptions& o) {
  opt::Options mo;
  mo.max_evaluations = o.max_iterations;
  mo.initial_step_scaled = 1.0;
  mo.xtol_rel_scaled = 1e-3;
  mo.ftol_rel = 0.0;
  mo.failure_penalty = 1e12;
  return mo;
}

namespace {

// The refinement's variables from `start`: log a on [log a_min, log a_max] and b on [0, b_max],
// each scaled by half a grid step.
std::vector<opt::Variable> RefinementVariables(const WaveScales& start, const CalibrationOptions& o) {
  const double log_a_min = std::log(o.a_min), log_a_max = std::log(o.a_max);
  const double log_a_step = (log_a_max - log_a_min) / (o.a_points - 1);  // the grid's step
  const double b_scale = o.b_max / (o.b_points - 1) / 2.0;
  return {{"log_first_order_scale", std::log(start.first_order), log_a_step / 2.0, log_a_min, log_a_max},
          {"suction_scale", start.suction, b_scale, 0.0, o.b_max}};
}

// Indices of `path` by mismatch, lowest first (ties: the lower index).
template <class Point>
std::vector<std::size_t> ByMismatch(const std::vector<Point>& path) {
  std::vector<std::size_t> order(path.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return path[x].mismatch < path[y].mismatch; });
  return order;
}

// The search of one case (CalibrateWith): every evaluated point goes into res.path.
struct CaseSearch {
  const CalibrationEvaluator& evaluate;
  const CalibrationTarget& target;
  const CalibrationOptions& o;
  CalibrationResult& res;

  bool Met(const CalibrationIterate& p) const {
    return p.status == "ok" && std::abs(p.mean_depth_ft - target.mean_depth_ft) <= o.mean_tolerance_ft &&
           std::abs(p.rms_about_mean_ft - target.rms_about_mean_ft) <= o.rms_tolerance_ft;
  }

  const CalibrationIterate& Eval(double a, double b, const std::string& phase) {
    CalibrationIterate p = evaluate(WaveScales{a, b});
    p.scales = WaveScales{a, b};
    p.phase = phase;
    const bool ok = p.status == "ok" && std::isfinite(p.mean_depth_ft) && std::isfinite(p.rms_about_mean_ft);
    if (!ok) {
      if (p.status == "ok") p.status = "non-finite mean or RMS";
      p.mean_depth_ft = p.rms_about_mean_ft = NAN;
      p.mismatch = kInf;
      ++res.failed_evaluations;
    } else {
      const double em = (p.mean_depth_ft - target.mean_depth_ft) / o.mean_tolerance_ft;
      const double er = (p.rms_about_mean_ft - target.rms_about_mean_ft) / o.rms_tolerance_ft;
      p.mismatch = em * em + er * er;
    }
    ++res.evaluations;
    res.path.push_back(std::move(p));
    return res.path.back();
  }

  std::size_t BestIndex() const {
    std::size_t k = 0;
    for (std::size_t i = 1; i < res.path.size(); ++i)
      if (res.path[i].mismatch < res.path[k].mismatch) k = i;
    return k;
  }

  // One COBYLA refinement from `start` (phase "refine <k>"), ended early at the first point
  // inside the tolerance box. The box is four constraints, linear in the normalised errors:
  // COBYLA's linear models of them give Newton-like steps towards the box, J ranks the points.
  // Minimise computes the constraints right after the objective at the same x (optimiser.h),
  // so they read the point just recorded.
  void Refine(const WaveScales& start, int k) {
    const std::string phase = "refine " + std::to_string(k);
    auto objective = [&](const std::vector<double>& x) {
      const CalibrationIterate& p = Eval(std::exp(x[0]), x[1], phase);
      if (Met(p)) throw TargetsMet{};
      return opt::Evaluation{std::isfinite(p.mismatch), p.mismatch, p.status};
    };
    auto err = [&](int which) {
      const CalibrationIterate& p = res.path.back();
      return which == 0 ? (p.mean_depth_ft - target.mean_depth_ft) / o.mean_tolerance_ft
                        : (p.rms_about_mean_ft - target.rms_about_mean_ft) / o.rms_tolerance_ft;
    };
    std::vector<opt::Constraint> box;
    for (int w = 0; w < 2; ++w)
      for (double sign : {1.0, -1.0})
        box.push_back([&err, w, sign](const std::vector<double>&) { return sign * err(w) - 1.0; });
    try {
      opt::Minimise(RefinementVariables(start, o), objective, box, CalibrationRefinementOptions(o));
    } catch (const TargetsMet&) {
    }
  }

  // Step 3: the best evaluated point, its status and the message.
  void Conclude() {
    const CalibrationIterate& best = res.path[BestIndex()];
    res.scales = best.scales;
    res.achieved_mean_depth_ft = best.mean_depth_ft;
    res.achieved_rms_about_mean_ft = best.rms_about_mean_ft;
    res.mismatch = best.mismatch;
    res.status = Met(best)                      ? CalibrationStatus::kTargetsMet
                 : std::isfinite(best.mismatch) ? CalibrationStatus::kTargetsNotMet
                                                : CalibrationStatus::kEverySimulationFailed;
    std::ostringstream m;
    if (res.status == CalibrationStatus::kEverySimulationFailed) {
      m << "Not converged: every one of the " << res.evaluations
        << " simulations failed (first: " << res.path.front().status << ").";
    } else if (res.ok()) {
      m << "Converged: a = " << Num(best.scales.first_order, 6) << ", b = "
        << Num(best.scales.suction, 6) << " give mean depth " << Num(best.mean_depth_ft, 6)
        << " ft (target " << Num(target.mean_depth_ft, 6) << ") and RMS "
        << Num(best.rms_about_mean_ft, 5) << " ft (target " << Num(target.rms_about_mean_ft, 5)
        << ").";
    } else {
      m << WhyNotMet(res.path, best, target, o);
    }
    m << " Grid " << o.a_points << " x " << o.b_points << " (a log-spaced in [" << Num(o.a_min, 4)
      << ", " << Num(o.a_max, 4) << "], b in [0, " << Num(o.b_max, 4) << "]), " << res.iterations
      << " COBYLA refinements; " << res.evaluations << " simulations (" << res.failed_evaluations
      << " failed).";
    res.message = m.str();
  }
};

}  // namespace

CalibrationResult CalibrateWith(const CalibrationEvaluator& evaluate,
                                const CalibrationTarget& target,
                                const CalibrationOptions& options) {
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument(why);
  const double cpu0 = ThreadCpuSeconds();
  CalibrationResult res;
  res.target = target;
  res.options = options;
  CaseSearch search{evaluate, target, options, res};
  // 1. Coarse grid and the start point.
  ForCoarseGrid(options, [&](double a, double b) { search.Eval(a, b, "grid"); });
  search.Eval(options.start.first_order, options.start.suction, "start");
  // 2. Refine from the best grid points (distinct cells, lowest J first, ties by index).
  const std::vector<std::size_t> order = ByMismatch(res.path);
  for (int k = 0; k < options.refine_starts && k < static_cast<int>(order.size()); ++k) {
    const CalibrationIterate s = res.path[order[k]];
    if (!std::isfinite(s.mismatch) || search.Met(res.path[search.BestIndex()])) break;
    ++res.iterations;
    search.Refine(s.scales, k + 1);
  }
  // 3. The best evaluated point.
  search.Conclude();
  res.cpu_s = ThreadCpuSeconds() - cpu0;
  return res;
}

CalibrationResult Calibrate(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                            const Protocol& protocol, const CalibrationTarget& target,
                            const CalibrationOptions& options) {
  auto evaluate = [&](const WaveScales& scales) {
    SeaCase c = sea;
    c.spec.scales = scales;
    const Evaluation e = Evaluate(model, c, initial, protocol, false);
    CalibrationIterate p;
    p.status = e.ok() ? "ok" : std::string(ToString(e.status)) + ": " + e.message;
    p.mean_depth_ft = e.metrics.mean_depth_ft;
    p.rms_about_mean_ft = e.metrics.rms_about_mean_ft;
    return p;
  };
  CalibrationResult res = CalibrateWith(evaluate, target, options);
  res.case_name = sea.spec.name;
  res.design = initial;
  return res;
}

std::string ModelKey(const SuboffModel& m) {
  std::ostringstream k;
  k.precision(17);
  k << "u " << m.speed_ft_s << " A";
  for (Eigen::Index i = 0; i < m.A.size(); ++i) k << " " << m.A(i);
  k << " B";
  for (Eigen::Index i = 0; i < m.B.size(); ++i) k << " " << m.B(i);
  k << " delta_max " << m.delta_max_rad << " second_order " << m.second_order.g1_ft_per_rad2 << " "
    << m.second_order.c1_per_rad << " " << m.second_order.g2_per_rad << " " << m.second_order.c2_per_ft
    << " inertia";
  for (Eigen::Index i = 0; i < m.disturbance_inertia.size(); ++i) k << " " << m.disturbance_inertia(i);
  k << " lever " << m.trim_shift_lever_ft << " hull " << m.hull.length_over_diameter << " "
    << m.hull.bow_end_fraction << " " << m.hull.parallel_end_fraction << " "
    << m.hull.water_density_slug_ft3 << " " << m.hull.gravity_ft_s2;
  return k.str();
}

std::string CalibrationKey(const SuboffModel& model, const SeaCase& sea, const Design& d,
                           const Protocol& p, const CalibrationTarget& t,
                           const CalibrationOptions& o) {
  SeaCase unscaled = sea;  // the scales are the unknowns: sea.spec.scales is not an input
  unscaled.spec.scales = WaveScales{};
  return "model " + ModelKey(model) + "; case " + CaseKey(unscaled) + "; design " + DesignKey(d) +
         "; protocol " + schema::Key(p) + "; target " + schema::Key(t) + "; options " + schema::Key(o);
}

const char* ToString(CalibrationStatus status) {
  switch (status) {
    case CalibrationStatus::kTargetsMet: return "targets_met";
    case CalibrationStatus::kTargetsNotMet: return "targets_not_met";
    case CalibrationStatus::kEverySimulationFailed: return "every_simulation_failed";
    case CalibrationStatus::kUncalibrated: return "uncalibrated";
  }
  return "unknown";
}

std::string CalibrationResult::BriefReport() const {
  const char* state = ok() ? "converged" : status == CalibrationStatus::kUncalibrated ? "uncalibrated" : "NOT converged";
  return std::string(state) + "; " + message;
}

const char* ToString(CalibrationMode mode) {
  switch (mode) {
    case CalibrationMode::kShared: return "shared";
    case CalibrationMode::kNone: return "none";
    case CalibrationMode::kJoint: return "joint";
    case CalibrationMode::kPerCase: break;
  }
  return "per_case";
}

namespace {

// J_c of one case's iterate (kInf when it failed).
double CaseMismatch(const CalibrationIterate& p, const CalibrationTarget& t,
                    const CalibrationOptions& o) {
  if (p.status != "ok" || !std::isfinite(p.mean_depth_ft) || !std::isfinite(p.rms_about_mean_ft))
    return kInf;
  const double em = (p.mean_depth_ft - t.mean_depth_ft) / o.mean_tolerance_ft;
  const double er = (p.rms_about_mean_ft - t.rms_about_mean_ft) / o.rms_tolerance_ft;
  return em * em + er * er;
}

bool CaseMet(const CalibrationIterate& p, const CalibrationTarget& t, const CalibrationOptions& o) {
  return std::isfinite(CaseMismatch(p, t, o)) &&
         std::abs(p.mean_depth_ft - t.mean_depth_ft) <= o.mean_tolerance_ft &&
         std::abs(p.rms_about_mean_ft - t.rms_about_mean_ft) <= o.rms_tolerance_ft;
}

// The status of one case at one point: met, missed, or its simulation failed.
CalibrationStatus CaseStatus(const CalibrationIterate& p, const CalibrationTarget& t,
                             const CalibrationOptions& o) {
  if (!std::isfinite(CaseMismatch(p, t, o))) return CalibrationStatus::kEverySimulationFailed;
  return CaseMet(p, t, o) ? CalibrationStatus::kTargetsMet : CalibrationStatus::kTargetsNotMet;
}

// One point (a, b) of the shared search: every case's iterate there.
struct SharedPoint {
  WaveScales scales;
  std::vector<CalibrationIterate> cases;
  double mismatch = 0.0;
};

}  // namespace

namespace {

// The search of one pair for every case (CalibrateSharedWith): every point into `path`.
struct SharedSearch {
  const std::vector<CalibrationEvaluator>& evaluators;
  const std::vector<CalibrationTarget>& targets;
  const CalibrationOptions& o;
  SharedCalibrationResult& res;
  std::vector<SharedPoint> path;

  const SharedPoint& Eval(double a, double b) {
    SharedPoint p;
    p.scales = WaveScales{a, b};
    bool failed = false;
    for (std::size_t c = 0; c < evaluators.size(); ++c) {
      CalibrationIterate it = evaluators[c](p.scales);
      it.scales = p.scales;
      it.phase = "shared";
      it.mismatch = CaseMismatch(it, targets[c], o);
      p.mismatch += it.mismatch;
      failed |= !std::isfinite(it.mismatch);
      p.cases.push_back(std::move(it));
    }
    res.failed_evaluations += failed;
    ++res.evaluations;
    path.push_back(std::move(p));
    return path.back();
  }

  bool AllMet(const SharedPoint& p) const {
    for (std::size_t c = 0; c < targets.size(); ++c)
      if (!CaseMet(p.cases[c], targets[c], o)) return false;
    return true;
  }

  // One COBYLA refinement from `start` with every case's tolerance box as constraints (as
  // CalibrateWith does for one): Newton-like steps where the cases agree; where they cannot all
  // be met the lowest J_shared seen is kept anyway. True when it ended inside every box.
  bool Refine(const WaveScales& start) {
    auto objective = [&](const std::vector<double>& x) {
      const SharedPoint& p = Eval(std::exp(x[0]), x[1]);
      if (AllMet(p)) throw TargetsMet{};
      return opt::Evaluation{std::isfinite(p.mismatch), p.mismatch, ""};
    };
    auto err = [&](std::size_t c, int which) {
      const CalibrationIterate& p = path.back().cases[c];
      return which == 0 ? (p.mean_depth_ft - targets[c].mean_depth_ft) / o.mean_tolerance_ft
                        : (p.rms_about_mean_ft - targets[c].rms_about_mean_ft) / o.rms_tolerance_ft;
    };
    std::vector<opt::Constraint> box;
    for (std::size_t c = 0; c < targets.size(); ++c)
      for (int w = 0; w < 2; ++w)
        for (double sign : {1.0, -1.0})
          box.push_back([&err, c, w, sign](const std::vector<double>&) { return sign * err(c, w) - 1.0; });
    try {
      opt::Minimise(RefinementVariables(start, o), objective, box, CalibrationRefinementOptions(o));
    } catch (const TargetsMet&) {
      return true;
    }
    return false;
  }
};

// What the shared pair `bp` gives case c (a CalibrationResult of that case, path empty).
CalibrationResult SharedCase(const SharedPoint& bp, std::size_t c, const std::string& name,
                             const CalibrationTarget& target, const CalibrationOptions& o,
                             int evaluations, const std::string& shared_sentence) {
  const CalibrationIterate& it = bp.cases[c];
  CalibrationResult cr;
  cr.case_name = name;
  cr.target = target;
  cr.options = o;
  cr.scales = bp.scales;
  cr.achieved_mean_depth_ft = it.mean_depth_ft;
  cr.achieved_rms_about_mean_ft = it.rms_about_mean_ft;
  cr.mismatch = it.mismatch;
  cr.status = CaseStatus(it, target, o);
  cr.evaluations = evaluations;
  std::ostringstream cm;
  cm << shared_sentence << " Here it gives mean depth " << Num(it.mean_depth_ft, 5) << " ft (target "
     << Num(target.mean_depth_ft, 5) << ") and RMS " << Num(it.rms_about_mean_ft, 4) << " ft (target "
     << Num(target.rms_about_mean_ft, 4) << "): " << (cr.ok() ? "both targets met." : "not both within tolerance.");
  cr.message = cm.str();
  return cr;
}

}  // namespace

SharedCalibrationResult CalibrateSharedWith(const std::vector<CalibrationEvaluator>& evaluators,
                                            const std::vector<CalibrationTarget>& targets,
                                            const std::vector<std::string>& names,
                                            const CalibrationOptions& o) {
  if (const std::string why = o.Validate(); !why.empty()) throw std::invalid_argument(why);
  if (evaluators.empty() || evaluators.size() != targets.size() || names.size() != targets.size())
    throw std::invalid_argument("CalibrateSharedWith: one evaluator, target and name per case.");
  SharedCalibrationResult res;
  SharedSearch search{evaluators, targets, o, res, {}};
  ForCoarseGrid(o, [&](double a, double b) { search.Eval(a, b); });
  search.Eval(o.start.first_order, o.start.suction);
  const std::vector<std::size_t> order = ByMismatch(search.path);
  std::vector<WaveScales> starts;
  for (int k = 0; k < o.refine_starts && k < static_cast<int>(order.size()); ++k)
    if (std::isfinite(search.path[order[k]].mismatch)) starts.push_back(search.path[order[k]].scales);
  for (const WaveScales& st : starts)
    if (search.Refine(st)) break;
  std::size_t best = 0;
  for (std::size_t i = 1; i < search.path.size(); ++i)
    if (search.path[i].mismatch < search.path[best].mismatch) best = i;
  const SharedPoint& bp = search.path[best];
  res.scales = bp.scales;
  res.mismatch = bp.mismatch;
  std::ostringstream m;
  m << "Shared calibration: one pair a = " << Num(bp.scales.first_order, 5) << ", b = "
    << Num(bp.scales.suction, 5) << " for the " << names.size() << " cases (lowest sum of the "
    << "cases' normalised mismatches over " << res.evaluations << " points, each a simulation of "
    << "every case).";
  bool every_case_met = std::isfinite(bp.mismatch);
  for (std::size_t c = 0; c < names.size(); ++c) {
    res.cases.push_back(SharedCase(bp, c, names[c], targets[c], o, res.evaluations, m.str()));
    every_case_met = every_case_met && res.cases.back().ok();
  }
  res.status = every_case_met                ? CalibrationStatus::kTargetsMet
               : std::isfinite(bp.mismatch) ? CalibrationStatus::kTargetsNotMet
                                            : CalibrationStatus::kEverySimulationFailed;
  res.message = m.str();
  return res;
}

namespace {

CalibrationIterate SimulateAt(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                              const Protocol& protocol, const WaveScales& scales) {
  SeaCase c = sea;
  c.spec.scales = scales;
  const Evaluation e = Evaluate(model, c, initial, protocol, false);
  CalibrationIterate p;
  p.scales = scales;
  p.status = e.ok() ? "ok" : std::string(ToString(e.status)) + ": " + e.message;
  p.mean_depth_ft = e.metrics.mean_depth_ft;
  p.rms_about_mean_ft = e.metrics.rms_about_mean_ft;
  return p;
}

}  // namespace

SharedCalibrationResult CalibrateShared(const SuboffModel& model,
                                        const std::vector<SharedCalibrationMember>& members,
                                        const Protocol& protocol, const CalibrationOptions& options) {
  {
    std::vector<CalibrationEvaluator> evals;
    std::vector<CalibrationTarget> targets;
    std::vector<std::string> names;
    for (const auto& m : members) {
      evals.push_back([&model, &m, &protocol](const WaveScales& s) {
        return SimulateAt(model, m.sea, m.design, protocol, s);
      });
      targets.push_back(m.target);
      names.push_back(m.sea.spec.name);
    }
    SharedCalibrationResult r = CalibrateSharedWith(evals, targets, names, options);
    for (std::size_t c = 0; c < r.cases.size(); ++c) r.cases[c].design = members[c].design;
    return r;
  }
}

CalibrationResult Uncalibrated(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                               const Protocol& protocol, const CalibrationTarget& target,
                               const CalibrationOptions& options) {
  {
    const CalibrationIterate p = SimulateAt(model, sea, initial, protocol, WaveScales{1.0, 1.0});
    CalibrationResult r;
    r.case_name = sea.spec.name;
    r.design = initial;
    r.target = target;
    r.options = options;
    r.scales = WaveScales{1.0, 1.0};
    r.achieved_mean_depth_ft = p.mean_depth_ft;
    r.achieved_rms_about_mean_ft = p.rms_about_mean_ft;
    r.mismatch = CaseMismatch(p, target, options);
    // Nothing was fitted, so no target can be missed; a failed run is still a failure.
    r.status = p.status == "ok" ? CalibrationStatus::kUncalibrated : CalibrationStatus::kEverySimulationFailed;
    r.evaluations = 1;
    r.failed_evaluations = p.status == "ok" ? 0 : 1;
    r.message = "No calibration (mode none): unit scales a = b = 1, the rebuilt wave physics "
                "alone. The initial design gives mean depth " + Num(p.mean_depth_ft, 5) +
                " ft (printed " + Num(target.mean_depth_ft, 5) + ") and RMS " +
                Num(p.rms_about_mean_ft, 4) + " ft (printed " + Num(target.rms_about_mean_ft, 4) +
                ")" + (p.status == "ok" ? "." : "; the run failed: " + p.status + ".");
    return r;
  }
}

}  // namespace smc::periscope
