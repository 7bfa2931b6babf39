#include "pipeline/steady_state/steady_state.h"

#include <ceres/ceres.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "pipeline/common/one_line.h"

namespace smc::steady {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Layout of the one-control law: indices into the error state.
struct LawView {
  const ControlLaw& law;
  bool integral() const { return law.states() == 5; }
  double K(int i) const { return law.K(0, i); }
  double S(int i) const { return law.S(i, 0); }
  double Ks() const { return law.Ks(0, 0); }
  double phi() const { return law.phi(0); }
  int plane() const { return law.planes.at(0); }
};

ControlLaw WithEta(const ControlLaw& law, double eta) {
  ControlLaw copy = law;
  copy.eta = Eigen::VectorXd::Constant(1, eta);
  return copy;
}

// Plant derivatives at q = 0 for given w, theta, z and stern (or bow) angle.
template <typename T>
void Derivatives(const SuboffModel& m, int plane, double F_d, double M_d, const T& w,
                 const T& theta, const T& delta, T* dx) {
  T x[kPlantStates] = {w, T(0.0), theta, T(0.0), T(0.0)};
  T planes[2] = {T(0.0), T(0.0)};
  planes[plane] = delta;
  T dist[2] = {T(F_d), T(M_d)};
  VerticalPlaneDerivatives(m, x, planes, dist, dx);
}

// The law's unclipped output for error state e; sign_override != 0 replaces satsign.
template <typename T>
T LawOutput(const ControlLaw& law, const T* e, int sign_override) {
  T sigma[1];
  SlidingSurfaces(law, e, static_cast<const T*>(nullptr), sigma);
  T u[1];
  if (sign_override != 0) {
    const T s(static_cast<double>(sign_override));
    UnclippedControl(law, e, sigma, u, &s);
  } else {
    UnclippedControl(law, e, sigma, u);
  }
  return u[0];
}

// ---- Residual functors (templated for Ceres autodiff) ----------------------

// Law-independent equilibrium with z' = 0: p = [w, theta, delta]; Eq. 169-172.
struct ForceBalance {
  const SuboffModel& m;
  int plane;
  double F_d, M_d;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    T dx[kPlantStates];
    Derivatives(m, plane, F_d, M_d, p[0], p[1], p[2], dx);
    r[0] = dx[kW];
    r[1] = dx[kQ];
    r[2] = dx[kZ];
    return true;
  }
};

// Equilibrium of Eq. 169-172 under the law, p = [w, theta, delta(, fourth)] with q = 0.
//   settled (Eq. 174-178):     kUnknowns = 4, fourth = z (zI for the integral law), sign = 0
//   drifting (basic, Eq. 180): kUnknowns = 3, depth drifts (no z' residual; K_z = 0, so the
//                              law does not see the drifting z), sign = +-1
//   windup (integral, Eq. 198-199): kUnknowns = 4, fourth = z (K_zI = 0), sign = +-1
// sign != 0 replaces satsign(sigma / phi) by the saturated switching term.
template <int kUnknowns>
struct UnderLaw {
  const SuboffModel& m;
  const ControlLaw& law;
  double F_d, M_d;
  int sign;
  bool fourth_is_zI;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    T dx[kPlantStates];
    Derivatives(m, law.planes[0], F_d, M_d, p[0], p[1], p[2], dx);
    T e[5] = {p[0], T(0.0), p[1], T(0.0), T(0.0)};
    if constexpr (kUnknowns == 4) e[fourth_is_zI ? 4 : 3] = p[3];
    int k = 0;
    r[k++] = dx[kW];
    r[k++] = dx[kQ];
    if constexpr (kUnknowns == 4) r[k++] = dx[kZ];
    r[k] = p[2] - LawOutput(law, e, sign);
    return true;
  }
};

// Thesis Eq. 174: the two force equations with w = u tan(theta), delta eliminated.
struct Eq174 {
  const SuboffModel& m;
  int plane;
  double F_d, M_d;
  template <typename T>
  bool operator()(const T* theta, T* r) const {
    using std::cos;
    using std::sin;
    using std::tan;
    const double b1 = m.B(0, plane), b2 = m.B(1, plane);
    const T w = T(m.speed_ft_s) * tan(theta[0]);
    const T fw = T(m.A(0, 0)) * w + T(m.A(0, 2)) * sin(theta[0]) + T(F_d) * cos(theta[0]);
    const T fq = T(m.A(1, 0)) * w + T(m.A(1, 2)) * sin(theta[0]) + T(M_d) * cos(theta[0]);
    r[0] = (T(b2) * fw - T(b1) * fq) * cos(theta[0]);
    return true;
  }
};

// Thesis Eq. 181-184: p = [theta, zdot], w = u tan(theta) + zdot, saturated law.
struct Eq181 {
  const SuboffModel& m;
  const ControlLaw& law;
  double F_d, M_d;
  int sign;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    using std::tan;
    const T w = T(m.speed_ft_s) * tan(p[0]) + p[1];  // Eq. 183
    T e[4] = {w, T(0.0), p[0], T(0.0)};
    const T delta = LawOutput(law, e, sign);        // Eq. 184
    T dx[kPlantStates];
    Derivatives(m, law.planes[0], F_d, M_d, w, p[0], delta, dx);
    r[0] = dx[kW];
    r[1] = dx[kQ];
    return true;
  }
};

struct SolveReport {
  bool ok = false;
  std::string status;
  int iterations = 0;
};

template <typename Functor, int kResiduals, int kParams>
SolveReport SolveWithCeres(const Functor& functor, double* params) {
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Functor, kResiduals, kParams>(new Functor(functor)), nullptr,
      params);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-20;
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-15;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  double r[kResiduals];
  functor(params, r);
  double worst = 0.0;
  for (double v : r) worst = std::max(worst, std::abs(v));
  SolveReport out;
  out.iterations = static_cast<int>(summary.iterations.size());
  std::ostringstream s;
  s << "Ceres " << ceres::TerminationTypeToString(summary.termination_type) << " after "
    << out.iterations << " iterations, max residual " << worst;
  out.ok = summary.termination_type != ceres::FAILURE && worst < 1e-11 && std::isfinite(worst);
  // Ceres names parameter blocks by address (%p): without it the status is deterministic.
  if (!out.ok) s << " (" << WithoutAddresses(summary.message) << ")";
  out.status = s.str();
  return out;
}

// Worst residual of the nonlinear equations at a row (0 equations the branch drops).
double EquationResidual(const SuboffModel& m, const ControlLaw& law, double F_d, double M_d,
                        const Row& row) {
  double dx[kPlantStates];
  Derivatives(m, law.planes[0], F_d, M_d, row.w_ft_s, row.theta_rad, row.delta_rad, dx);
  double worst = std::max(std::abs(dx[kW]), std::abs(dx[kQ]));
  worst = std::max(worst, std::abs(dx[kZ] - row.zdot_ft_s));
  return worst;
}

// ---- Linear analysis (Eq. 153-168) -----------------------------------------

struct LinearSettled {  // eta >= eta_crit part independent of eta
  double w, theta, delta;
};

LinearSettled LinearForceBalance(const SuboffModel& m, int plane, double F_d, double M_d) {
  const double u = m.speed_ft_s;
  Eigen::Matrix2d M;
  M << m.A(0, 0) * u + m.A(0, 2), m.B(0, plane), m.A(1, 0) * u + m.A(1, 2), m.B(1, plane);
  const Eigen::Vector2d x = M.lu().solve(Eigen::Vector2d(-F_d, -M_d));  // Eq. 158-160
  return {u * x(0), x(0), x(1)};
}

Row Base(Mode mode, double eta) {
  Row row;
  row.mode = mode;
  row.eta = eta;
  return row;
}

// Fills sigma and z (or zI) of a settled row from the law (Eq. 178; 161 linear).
void SettleFromLaw(const LawView& v, Row& row) {
  const double linear = v.K(0) * row.w_ft_s + v.K(2) * row.theta_rad;
  row.sigma = v.phi() * (row.delta_rad - linear) / (v.Ks() * row.eta);
  const double rest = row.sigma - v.S(0) * row.w_ft_s - v.S(2) * row.theta_rad;
  if (v.integral()) {
    row.z_ft = 0.0;
    row.zI_ft_s = rest / v.S(4);
  } else {
    row.z_ft = rest / v.S(3);
  }
  row.zdot_ft_s = 0.0;
  row.drifting = false;
}

int Sign(double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

double CritFrom(const LawView& v, double w, double theta, double delta) {
  return std::abs((delta - v.K(0) * w - v.K(2) * theta) / v.Ks());  // Eq. 179
}

// ---- Modes -----------------------------------------------------------------

Row AsPrinted(const Request& rq, double eta, double eta_crit) {
  const LawView v{rq.law};
  const SuboffModel& m = rq.model;
  Row row = Base(Mode::kAsPrinted, eta);
  const LinearSettled lin = LinearForceBalance(m, v.plane(), rq.F_d, rq.M_d);
  double theta = lin.theta;
  const SolveReport r174 = SolveWithCeres<Eq174, 1, 1>(Eq174{m, v.plane(), rq.F_d, rq.M_d}, &theta);
  if (!r174.ok) {
    row.message = "Eq. 174: " + r174.status;
    return row;
  }
  const double w = m.speed_ft_s * std::tan(theta);                                   // Eq. 175
  const double b1 = m.B(0, v.plane());
  const double delta = -(m.A(0, 0) * w + m.A(0, 2) * std::sin(theta) + rq.F_d) / b1;  // Eq. 177
  const bool settled = eta >= eta_crit && eta > 0.0;
  if (settled || v.integral()) {
    row.w_ft_s = w;
    row.theta_rad = theta;
    row.delta_rad = delta;
    row.iterations = r174.iterations;
    row.message = "Eq. 174-178: " + r174.status;
    row.status = SolveStatus::kSolved;
    if (settled) {
      SettleFromLaw(v, row);
    } else {  // integral law below critical: Eq. 199, zI winds up
      row.sign_sigma = rq.as_printed_sign_sigma;
      const double lin_part = v.K(0) * w + v.K(2) * theta;
      row.z_ft = (delta - lin_part - eta * v.Ks() * row.sign_sigma) / v.K(3);
      row.zI_ft_s = row.sign_sigma * v.S(4) > 0 ? kInf : -kInf;
      row.sigma = row.sign_sigma * kInf;
      row.message = "Eq. 174-177, 199: " + r174.status;
    }
    return row;
  }
  // Saturated basic law: Eq. 181-184 with the thesis's sign choice (none at eta = 0).
  row.sign_sigma = eta > 0.0 ? rq.as_printed_sign_sigma : 0;
  const ControlLaw law = WithEta(rq.law, eta);
  double p[2] = {theta, 0.0};
  const SolveReport r181 =
      SolveWithCeres<Eq181, 2, 2>(Eq181{m, law, rq.F_d, rq.M_d, row.sign_sigma}, p);
  row.message = "Eq. 181-184: " + r181.status;
  row.iterations = r181.iterations;
  if (!r181.ok) return row;
  row.theta_rad = p[0];
  row.zdot_ft_s = p[1];
  row.w_ft_s = m.speed_ft_s * std::tan(p[0]) + p[1];
  row.delta_rad = v.K(0) * row.w_ft_s + v.K(2) * row.theta_rad + eta * v.Ks() * row.sign_sigma;
  row.drifting = true;
  row.z_ft = row.zdot_ft_s > 0 ? kInf : -kInf;
  row.sigma = row.sign_sigma * kInf;
  row.status = SolveStatus::kSolved;
  return row;
}

// Consistent mode, eta >= eta_crit: the unsaturated equilibrium under the law (Eq. 169-178),
// from the law-independent force balance closed by the law.
Row ConsistentSettled(const Request& rq, double eta, const LinearSettled& lin) {
  const LawView v{rq.law};
  const SuboffModel& m = rq.model;
  const ControlLaw law = WithEta(rq.law, eta);
  Row row = Base(Mode::kConsistent, eta);
  double p[4] = {lin.w, lin.theta, lin.delta, 0.0};
  {  // start from the law-independent balance, then close the loop
    double b[3] = {lin.w, lin.theta, lin.delta};
    SolveWithCeres<ForceBalance, 3, 3>(ForceBalance{m, v.plane(), rq.F_d, rq.M_d}, b);
    Row guess = Base(Mode::kConsistent, eta);
    guess.w_ft_s = b[0];
    guess.theta_rad = b[1];
    guess.delta_rad = b[2];
    SettleFromLaw(v, guess);
    p[0] = b[0];
    p[1] = b[1];
    p[2] = b[2];
    p[3] = v.integral() ? guess.zI_ft_s : guess.z_ft;
  }
  const SolveReport r = SolveWithCeres<UnderLaw<4>, 4, 4>(
      UnderLaw<4>{m, law, rq.F_d, rq.M_d, 0, v.integral()}, p);
  row.message = r.status;
  row.iterations = r.iterations;
  if (!r.ok) return row;
  row.w_ft_s = p[0];
  row.theta_rad = p[1];
  row.delta_rad = p[2];
  if (v.integral()) {
    row.z_ft = 0.0;
    row.zI_ft_s = p[3];
  } else {
    row.z_ft = p[3];
  }
  double e[5] = {p[0], 0.0, p[1], v.integral() ? 0.0 : p[3], v.integral() ? p[3] : 0.0};
  double sigma[1];
  SlidingSurfaces(law, e, static_cast<const double*>(nullptr), sigma);
  row.sigma = sigma[0];
  if (std::abs(row.sigma / v.phi()) > 1.0 + 1e-9) {
    row.message += "; |sigma/phi| > 1: not on the unsaturated branch";
    row.status = SolveStatus::kOffBranch;
    return row;
  }
  row.status = SolveStatus::kSolved;
  row.max_equation_residual = EquationResidual(m, law, rq.F_d, rq.M_d, row);
  return row;
}

// Consistent mode, eta < eta_crit: the saturated law with sign(sigma) = `sign` (Eq. 180-184;
// with the integral law z settles and zI winds up, Eq. 198-199). The candidate is kSolved only
// when the drift (or windup) it produces has that sign; `tried` gets a line either way.
Row SaturatedCandidate(const Request& rq, double eta, const LinearSettled& lin, int sign,
                       std::string& tried) {
  const LawView v{rq.law};
  const SuboffModel& m = rq.model;
  const ControlLaw law = WithEta(rq.law, eta);
  Row cand = Base(Mode::kConsistent, eta);
  cand.sign_sigma = eta > 0.0 ? sign : 0;
  SolveReport r;
  bool consistent = false;
  if (v.integral()) {
    double p[4] = {lin.w, lin.theta, lin.delta, 0.0};
    r = SolveWithCeres<UnderLaw<4>, 4, 4>(UnderLaw<4>{m, law, rq.F_d, rq.M_d, sign, false}, p);
    cand.w_ft_s = p[0];
    cand.theta_rad = p[1];
    cand.delta_rad = p[2];
    cand.z_ft = p[3];
    cand.zI_ft_s = Sign(cand.z_ft) > 0 ? kInf : -kInf;
    consistent = eta == 0.0 || Sign(v.S(4) * cand.z_ft) == sign;
    tried += " sign " + std::to_string(sign) + ": " + r.status +
             (consistent ? "" : " (sign inconsistent with the windup)") + ";";
  } else {
    double p[3] = {lin.w, lin.theta, lin.delta};
    r = SolveWithCeres<UnderLaw<3>, 3, 3>(UnderLaw<3>{m, law, rq.F_d, rq.M_d, sign, false}, p);
    cand.w_ft_s = p[0];
    cand.theta_rad = p[1];
    cand.delta_rad = p[2];
    cand.zdot_ft_s = p[0] * std::cos(p[1]) - m.speed_ft_s * std::sin(p[1]);  // Eq. 172
    cand.drifting = true;
    cand.z_ft = cand.zdot_ft_s > 0 ? kInf : -kInf;
    consistent = eta == 0.0 || Sign(v.S(3) * cand.zdot_ft_s) == sign;
    tried += " sign " + std::to_string(sign) + ": " + r.status +
             (consistent ? "" : " (sign inconsistent with the drift)") + ";";
  }
  if (!r.ok || !consistent) return cand;
  cand.sigma = sign * kInf;
  cand.iterations = r.iterations;
  cand.message = r.status + (eta > 0.0 ? ", sign(sigma) = " + std::to_string(sign) +
                                            " follows from the drift"
                                      : std::string(", linear part of the law alone"));
  cand.status = SolveStatus::kSolved;
  cand.max_equation_residual = EquationResidual(m, law, rq.F_d, rq.M_d, cand);
  return cand;
}

Row Consistent(const Request& rq, double eta, double eta_crit) {
  const LinearSettled lin = LinearForceBalance(rq.model, LawView{rq.law}.plane(), rq.F_d, rq.M_d);
  if (eta >= eta_crit && eta > 0.0) return ConsistentSettled(rq, eta, lin);
  // Saturated: try both signs, keep the one the drift itself produces.
  std::string tried;
  for (int sign : {+1, -1}) {
    Row cand = SaturatedCandidate(rq, eta, lin, sign, tried);
    if (cand.ok()) return cand;
  }
  Row row = Base(Mode::kConsistent, eta);
  row.status = SolveStatus::kNoConsistentSign;
  row.message = "no saturated steady state with a self-consistent sign:" + tried;
  return row;
}

Row Linear(const Request& rq, double eta, double eta_crit) {
  const LawView v{rq.law};
  const SuboffModel& m = rq.model;
  Row row = Base(Mode::kLinear, eta);
  const LinearSettled lin = LinearForceBalance(m, v.plane(), rq.F_d, rq.M_d);
  row.status = SolveStatus::kSolved;
  row.message = "closed form (Eq. 158-168)";
  if ((eta >= eta_crit && eta > 0.0) || v.integral()) {
    row.w_ft_s = lin.w;
    row.theta_rad = lin.theta;
    row.delta_rad = lin.delta;
    if (eta >= eta_crit && eta > 0.0) {
      SettleFromLaw(v, row);
    } else {
      const double lin_part = v.K(0) * lin.w + v.K(2) * lin.theta;
      for (int sign : {+1, -1}) {
        const double z = (lin.delta - lin_part - eta * v.Ks() * sign) / v.K(3);  // Eq. 199
        if (Sign(v.S(4) * z) == sign || eta == 0.0) {
          row.z_ft = z;
          row.sign_sigma = sign;
          break;
        }
      }
      row.zI_ft_s = Sign(row.z_ft) > 0 ? kInf : -kInf;
      row.sigma = row.sign_sigma * kInf;
    }
    return row;
  }
  const double u = m.speed_ft_s;
  const int pl = v.plane();
  for (int sign : {+1, -1}) {  // Eq. 164-168
    Eigen::Matrix2d M;
    M << m.A(0, 0) + m.B(0, pl) * v.K(0), m.A(0, 2) + m.B(0, pl) * v.K(2),
        m.A(1, 0) + m.B(1, pl) * v.K(0), m.A(1, 2) + m.B(1, pl) * v.K(2);
    const double sw = eta * v.Ks() * sign;
    const Eigen::Vector2d x =
        M.lu().solve(Eigen::Vector2d(-rq.F_d - m.B(0, pl) * sw, -rq.M_d - m.B(1, pl) * sw));
    const double zdot = x(0) - u * x(1);
    if (eta > 0.0 && Sign(v.S(3) * zdot) != sign) continue;
    row.w_ft_s = x(0);
    row.theta_rad = x(1);
    row.delta_rad = v.K(0) * x(0) + v.K(2) * x(1) + sw;
    row.zdot_ft_s = zdot;
    row.drifting = true;
    row.z_ft = zdot > 0 ? kInf : -kInf;
    row.sign_sigma = eta > 0.0 ? sign : 0;
    row.sigma = sign * kInf;
    return row;
  }
  row.status = SolveStatus::kNoConsistentSign;
  row.message = "linear saturated branch: no self-consistent sign";
  return row;
}

}  // namespace

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved: return "solved";
    case SolveStatus::kNotConverged: return "not_converged";
    case SolveStatus::kOffBranch: return "off_branch";
    case SolveStatus::kNoConsistentSign: return "no_consistent_sign";
    case SolveStatus::kCriticalGainFailed: return "critical_gain_failed";
  }
  return "?";
}

std::string ToString(Mode mode) {
  switch (mode) {
    case Mode::kAsPrinted: return "as_printed";
    case Mode::kConsistent: return "consistent";
    case Mode::kLinear: return "linear";
  }
  return "?";
}

EtaCrit CriticalGain(const Request& rq, Mode mode) {
  const LawView v{rq.law};
  const SuboffModel& m = rq.model;
  EtaCrit out;
  const LinearSettled lin = LinearForceBalance(m, v.plane(), rq.F_d, rq.M_d);
  if (mode == Mode::kLinear) {
    out.value = CritFrom(v, lin.w, lin.theta, lin.delta);  // Eq. 163
    out.status = SolveStatus::kSolved;
    out.message = "closed form (Eq. 163)";
    return out;
  }
  if (mode == Mode::kAsPrinted) {
    const Row row = AsPrinted(rq, kInf, 0.0);
    out.status = row.status;
    out.message = row.message;
    if (row.ok()) out.value = CritFrom(v, row.w_ft_s, row.theta_rad, row.delta_rad);
    return out;
  }
  double b[3] = {lin.w, lin.theta, lin.delta};
  const SolveReport r =
      SolveWithCeres<ForceBalance, 3, 3>(ForceBalance{m, v.plane(), rq.F_d, rq.M_d}, b);
  out.status = r.ok ? SolveStatus::kSolved : SolveStatus::kNotConverged;
  out.message = r.status;
  if (r.ok) out.value = CritFrom(v, b[0], b[1], b[2]);
  return out;
}

Row SolveSteadyState(const Request& rq, Mode mode, double eta) {
  const EtaCrit crit = CriticalGain(rq, mode);
  if (!crit.ok()) {
    Row row = Base(mode, eta);
    row.status = SolveStatus::kCriticalGainFailed;
    row.message = "critical gain: " + crit.message;
    return row;
  }
  switch (mode) {
    case Mode::kAsPrinted: return AsPrinted(rq, eta, crit.value);
    case Mode::kConsistent: return Consistent(rq, eta, crit.value);
    case Mode::kLinear: return Linear(rq, eta, crit.value);
  }
  return Base(mode, eta);
}

Result SolveAll(const Request& rq) {
  Result out;
  out.eta_crit_as_printed = CriticalGain(rq, Mode::kAsPrinted);
  out.eta_crit_consistent = CriticalGain(rq, Mode::kConsistent);
  out.eta_crit_linear = CriticalGain(rq, Mode::kLinear);
  for (double ratio : rq.eta_over_eta_crit) {
    for (Mode mode : {Mode::kAsPrinted, Mode::kConsistent, Mode::kLinear}) {
      const EtaCrit& crit = mode == Mode::kAsPrinted    ? out.eta_crit_as_printed
                            : mode == Mode::kConsistent ? out.eta_crit_consistent
                                                        : out.eta_crit_linear;
      Row row = Base(mode, ratio * crit.value);
      if (crit.ok()) {
        const double eta = ratio * crit.value;
        row = mode == Mode::kAsPrinted    ? AsPrinted(rq, eta, crit.value)
              : mode == Mode::kConsistent ? Consistent(rq, eta, crit.value)
                                          : Linear(rq, eta, crit.value);
      } else {
        row.status = SolveStatus::kCriticalGainFailed;
        row.message = "critical gain: " + crit.message;
      }
      row.eta_over_eta_crit = ratio;
      out.rows.push_back(row);
    }
  }
  return out;
}

}  // namespace smc::steady
