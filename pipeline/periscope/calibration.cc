#include "pipeline/periscope/calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace smc::periscope {
namespace {

struct Point {
  bool ok = false;
  std::string status;
  Eigen::Vector2d f = Eigen::Vector2d::Zero();  // [mean - mean*, rms - rms*]
  double mean = NAN, rms = NAN;
};

}  // namespace

CalibrationResult Calibrate(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                            const Protocol& protocol, const CalibrationTarget& target,
                            const CalibrationOptions& options) {
  CalibrationResult res;
  res.case_name = sea.spec.name;
  res.design = initial;
  res.target = target;
  res.options = options;
  auto eval = [&](const Eigen::Vector2d& ab) {
    SeaCase c = sea;
    c.spec.scales = WaveScales{ab(0), ab(1)};
    const Evaluation e = Evaluate(model, c, initial, protocol, false);
    ++res.evaluations;
    Point p;
    p.ok = e.ok();
    p.status = e.ok() ? "ok" : std::string(ToString(e.status)) + ": " + e.message;
    if (p.ok) {
      p.mean = e.metrics.mean_depth_ft;
      p.rms = e.metrics.rms_about_mean_ft;
      p.f = {p.mean - target.mean_depth_ft, p.rms - target.rms_about_mean_ft};
    }
    return p;
  };
  auto converged = [&](const Point& p) {
    return p.ok && std::abs(p.f(0)) <= options.mean_tolerance_ft &&
           std::abs(p.f(1)) <= options.rms_tolerance_ft;
  };
  auto record = [&](const Eigen::Vector2d& ab, const Point& p) {
    res.path.push_back({WaveScales{ab(0), ab(1)}, p.mean, p.rms, p.status});
    res.scales = WaveScales{ab(0), ab(1)};
    res.achieved_mean_depth_ft = p.mean;
    res.achieved_rms_about_mean_ft = p.rms;
  };

  Eigen::Vector2d x(options.start.first_order, options.start.suction);
  Point px = eval(x);
  record(x, px);
  if (!px.ok) {
    res.message = "the initial design fails at the starting scales: " + px.status;
    return res;
  }
  while (!converged(px) && res.iterations < options.max_iterations) {
    ++res.iterations;
    Eigen::Matrix2d J;
    const double h[2] = {0.01 * std::max(x(0), 0.1), 0.01 * std::max(x(1), 1.0)};
    bool fd_ok = true;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d xk = x;
      xk(k) += h[k];
      const Point pk = eval(xk);
      if (!pk.ok) {
        fd_ok = false;
        break;
      }
      J.col(k) = (pk.f - px.f) / h[k];
    }
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(J);
    if (!fd_ok || !lu.isInvertible()) {
      res.message = "the finite-difference Jacobian failed or is singular at iteration " +
                    std::to_string(res.iterations);
      return res;
    }
    const Eigen::Vector2d step = -lu.solve(px.f);
    bool accepted = false;
    for (double lambda = 1.0; lambda >= 1.0 / 64.0; lambda *= 0.5) {
      const Eigen::Vector2d xn = (x + lambda * step).cwiseMax(0.0);
      const Point pn = eval(xn);
      if (pn.ok && pn.f.norm() < px.f.norm()) {
        x = xn;
        px = pn;
        record(x, px);
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      res.message = "no decrease along the Newton step at iteration " +
                    std::to_string(res.iterations) + "; ";
      break;
    }
  }
  if (!converged(px) && x(1) == 0.0) {
    // The suction scale sits at its bound b = 0: the mean-depth target is out of reach with a
    // non-negative suction force. Fit a to the RMS alone (secant), keep b = 0, and say so.
    res.message += "suction scale at its bound 0 (mean target unreachable with b >= 0): a fitted "
                   "to the RMS alone; ";
    Eigen::Vector2d x0 = x, x1 = x;
    x1(0) = x(0) * (1.0 + 0.02 * (px.f(1) > 0 ? -1.0 : 1.0));
    Point p0 = px, p1 = eval(x1);
    for (int k = 0; k < options.max_iterations && p1.ok; ++k) {
      if (std::abs(p1.f(1)) <= options.rms_tolerance_ft || p1.f(1) == p0.f(1)) break;
      const double a2 = std::max(0.0, x1(0) - p1.f(1) * (x1(0) - x0(0)) / (p1.f(1) - p0.f(1)));
      x0 = x1;
      p0 = p1;
      x1(0) = a2;
      p1 = eval(x1);
    }
    if (p1.ok && std::abs(p1.f(1)) < std::abs(px.f(1))) {
      x = x1;
      px = p1;
      record(x, px);
    }
  }
  res.converged = converged(px);
  std::ostringstream m;
  m.precision(6);
  m << res.message << (res.converged ? "converged" : "not converged") << " after " << res.iterations
    << " Newton iterations (" << res.evaluations << " simulations): a = " << x(0)
    << ", b = " << x(1) << ", mean " << px.mean << " ft (target " << target.mean_depth_ft
    << "), RMS " << px.rms << " ft (target " << target.rms_about_mean_ft << ").";
  res.message = m.str();
  return res;
}

}  // namespace smc::periscope
