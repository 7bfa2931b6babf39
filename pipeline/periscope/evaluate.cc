#include "pipeline/periscope/evaluate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pipeline/common/dense_decompositions.h"
#include "pipeline/common/units.h"
#include "pipeline/design/law_builder.h"
#include "pipeline/design/utkin.h"

namespace smc::periscope {
namespace {

using units::kRadToDeg;

const std::vector<std::pair<Scheme, const char*>>& SchemeNames() {
  static const std::vector<std::pair<Scheme, const char*>> names = {
      {Scheme::kSmcBasic, "smc_basic"},
      {Scheme::kSmcFeedforward, "smc_feedforward"},
      {Scheme::kSmcIntegral, "smc_integral"},
      {Scheme::kFullState, "full_state"},
      {Scheme::kFullStateFeedforward, "full_state_feedforward"},
      {Scheme::kFullStateIntegral, "full_state_integral"}};
  return names;
}

void SortEigenvalues(std::vector<Complex>* ev) {
  std::sort(ev->begin(), ev->end(), [](const Complex& a, const Complex& b) {
    if (a.real() != b.real()) return a.real() < b.real();
    return a.imag() > b.imag();
  });
}

double MaxReal(const std::vector<Complex>& ev) {
  double m = -INFINITY;
  for (const Complex& c : ev) m = std::max(m, c.real());
  return m;
}

BuiltScheme Fail(EvalStatus status, std::string message) {
  BuiltScheme b;
  b.status = status;
  b.message = std::move(message);
  return b;
}

bool AllFinite(const Eigen::MatrixXd& m) { return m.allFinite(); }

}  // namespace

const char* ToString(Scheme scheme) {
  for (const auto& [s, n] : SchemeNames())
    if (s == scheme) return n;
  return "?";
}

std::optional<Scheme> SchemeFromString(const std::string& name) {
  for (const auto& [s, n] : SchemeNames())
    if (name == n) return s;
  return std::nullopt;
}

bool IsSlidingMode(Scheme s) {
  return s == Scheme::kSmcBasic || s == Scheme::kSmcFeedforward || s == Scheme::kSmcIntegral;
}
bool HasIntegral(Scheme s) { return s == Scheme::kSmcIntegral || s == Scheme::kFullStateIntegral; }
bool HasFeedforward(Scheme s) {
  return s == Scheme::kSmcFeedforward || s == Scheme::kFullStateFeedforward;
}

const char* ToString(EvalStatus status) {
  switch (status) {
    case EvalStatus::kOk: return "ok";
    case EvalStatus::kInvalidInput: return "invalid_input";
    case EvalStatus::kDesignFailed: return "design_failed";
    case EvalStatus::kSimulationFailed: return "simulation_failed";
    case EvalStatus::kLeftEnvelope: return "left_envelope";
  }
  return "?";
}

Design EmptyDesign(Scheme scheme) {
  Design d;
  d.scheme = scheme;
  if (IsSlidingMode(scheme)) {
    d.S_lower = Eigen::MatrixXd::Zero(HasIntegral(scheme) ? 3 : 2, 2);
  } else {
    d.log10_Q.assign(HasIntegral(scheme) ? 5 : 4, 0.0);
  }
  return d;
}

std::vector<std::string> VariableNames(Scheme scheme) {
  std::vector<std::string> v;
  if (IsSlidingMode(scheme)) {
    v = {"S_theta_1", "S_theta_2", "S_z_1", "S_z_2"};
    if (HasIntegral(scheme)) v.insert(v.end(), {"S_zI_1", "S_zI_2"});
    v.insert(v.end(), {"eta_1", "eta_2"});
  } else {
    v = {"log10_Q_w", "log10_Q_q", "log10_Q_theta", "log10_Q_z"};
    if (HasIntegral(scheme)) v.push_back("log10_Q_zI");
  }
  v.insert(v.end(), {"H_klb", "F_klb"});
  if (HasFeedforward(scheme)) v.push_back("w_co_rad_s");
  return v;
}

std::vector<double> ToVector(const Design& d) {
  std::vector<double> v;
  if (IsSlidingMode(d.scheme)) {
    for (int i = 0; i < d.S_lower.rows(); ++i)
      for (int j = 0; j < d.S_lower.cols(); ++j) v.push_back(d.S_lower(i, j));
    v.push_back(d.eta(0));
    v.push_back(d.eta(1));
  } else {
    v = d.log10_Q;
  }
  v.push_back(d.trim.heavy_klb);
  v.push_back(d.trim.shift_aft_klb);
  if (HasFeedforward(d.scheme)) v.push_back(d.w_co_rad_s);
  return v;
}

Design FromVector(const Design& base, const std::vector<double>& v) {
  const std::size_t n = VariableNames(base.scheme).size();
  if (v.size() != n)
    throw std::invalid_argument(std::string("FromVector: scheme ") + ToString(base.scheme) +
                                " has " + std::to_string(n) + " design variables, got " +
                                std::to_string(v.size()) + ".");
  Design d = base;
  std::size_t k = 0;
  if (IsSlidingMode(d.scheme)) {
    d.S_lower.resize(HasIntegral(d.scheme) ? 3 : 2, 2);
    for (int i = 0; i < d.S_lower.rows(); ++i)
      for (int j = 0; j < 2; ++j) d.S_lower(i, j) = v[k++];
    d.eta(0) = v[k++];
    d.eta(1) = v[k++];
  } else {
    d.log10_Q.assign(v.begin(), v.begin() + (HasIntegral(d.scheme) ? 5 : 4));
    k = d.log10_Q.size();
  }
  d.trim.heavy_klb = v[k++];
  d.trim.shift_aft_klb = v[k++];
  if (HasFeedforward(d.scheme)) d.w_co_rad_s = v[k++];
  return d;
}

std::string Protocol::Validate() const { return schema::Validate(*this); }

SeaCase MakeSeaCase(const SuboffModel& model, const Case& spec) {
  return SeaCase{spec, BuildWaveField(model, spec)};
}

std::optional<Eigen::VectorXd> LinearSteadyError(const BuiltScheme& b, const Eigen::Vector2d& d) {
  const long n = b.A_cl.rows();
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, 2);
  E(0, 0) = 1.0;
  E(1, 1) = 1.0;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(b.A_cl);
  if (!lu.isInvertible()) return std::nullopt;
  Eigen::VectorXd e = -lu.solve((E + b.E_cl) * d);
  if (!e.allFinite()) return std::nullopt;
  return e;
}

namespace {

// The design's own inputs of a scheme ("" when valid).
std::string DesignInputError(const Design& design) {
  const bool integral = HasIntegral(design.scheme);
  const int n = integral ? 5 : 4;
  if (!std::isfinite(design.trim.heavy_klb) || !std::isfinite(design.trim.shift_aft_klb))
    return "Design.trim: H and F must be finite.";
  if (HasFeedforward(design.scheme) && !(design.w_co_rad_s > 0.0 && std::isfinite(design.w_co_rad_s)))
    return "Design.w_co_rad_s = " + std::to_string(design.w_co_rad_s) + " must satisfy 0 < w_co < inf.";
  if (IsSlidingMode(design.scheme)) {
    if (design.S_lower.rows() != n - 2 || design.S_lower.cols() != 2 || !AllFinite(design.S_lower))
      return "Design.S_lower must be a finite " + std::to_string(n - 2) + " x 2 matrix (rows theta, z" +
             (integral ? ", zI" : "") + ").";
    if (!(design.eta.array() >= 0.0).all() || !design.eta.allFinite())
      return "Design.eta must be finite and non-negative.";
    if (!(design.phi.array() > 0.0).all() || !design.phi.allFinite())
      return "Design.phi must be finite and positive.";
    return "";
  }
  if (static_cast<int>(design.log10_Q.size()) != n)
    return "Design.log10_Q must have " + std::to_string(n) + " entries.";
  for (double l : design.log10_Q)
    if (!std::isfinite(l) || std::abs(l) > 12.0) return "Design.log10_Q entries must lie in [-12, 12].";
  if (!(design.R_diag.array() > 0.0).all()) return "Design.R_diag must be positive.";
  return "";
}

// The sliding mode law of the design (K, Ks from S, Eq. 129, 149) and its linear loop inside
// the boundary layer (Eq. 223-224 for the feedforward gain); false with b's status when it fails.
bool SlidingModeLaw(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& E,
                    const Design& design, BuiltScheme& b) {
  const int n = static_cast<int>(A.rows());
  ControlLaw& law = b.problem.law;
  Eigen::MatrixXd S(n, 2);
  S.topRows(2).setIdentity();
  S.bottomRows(n - 2) = design.S_lower;
  const design::SurfaceDesign gd = design::GainsFromSurface(A, B, S);
  if (!gd.ok || !gd.K.allFinite() || !gd.Ks.allFinite()) {
    b = Fail(EvalStatus::kDesignFailed, "GainsFromSurface: " + gd.message);
    return false;
  }
  law.family = LawFamily::kSlidingMode;
  law.S = S;
  law.K = gd.K;
  law.Ks = gd.Ks;
  law.eta = design.eta;
  law.phi = design.phi;
  b.eigenvalues = gd.eigenvalues;
  const Eigen::MatrixXd L = (design.eta.array() / design.phi.array()).matrix().asDiagonal();
  b.A_cl = A + B * (gd.K + gd.Ks * L * S.transpose());
  if (!HasFeedforward(design.scheme)) return true;
  // Eq. 223-224: G = S_z^T [G_F, G_M], [G_F, G_M] the z row of -A_cl^-1 E.
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(b.A_cl);
  if (!lu.isInvertible()) {
    b = Fail(EvalStatus::kDesignFailed,
             "the linear loop inside the boundary layer is singular (eta = 0?): no feedforward gain "
             "(Eq. 223).");
    return false;
  }
  const Eigen::RowVector2d g = (-lu.solve(E)).row(kZ);
  b.feedforward_gain = S.row(kZ).transpose() * g;
  b.E_cl = B * gd.Ks * L * b.feedforward_gain;
  return true;
}

// The full-state law of the design (LQR on 10^log10_Q, R; Chapter IV rebuilt) and its loop;
// false with b's status when it fails.
bool StateFeedbackLaw(const SuboffModel& model, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                      const Design& design, BuiltScheme& b) {
  design::LawRequest rq;
  rq.planes = b.problem.law.planes;
  rq.integral = HasIntegral(design.scheme);
  rq.family = LawFamily::kStateFeedback;
  rq.delta_max_rad = model.delta_max_rad;
  rq.spec.source = design::LawSource::kLqr;
  for (double l : design.log10_Q) rq.spec.Q_diag.push_back(std::pow(10.0, l));
  rq.spec.R_diag = {design.R_diag(0), design.R_diag(1)};
  const design::BuiltLaw bl = design::BuildLaw(model, rq);
  if (!bl.ok || !bl.law.K.allFinite()) {
    b = Fail(EvalStatus::kDesignFailed, "LQR: " + bl.message);
    return false;
  }
  ControlLaw& law = b.problem.law;
  law = bl.law;
  law.name = ToString(design.scheme);
  b.eigenvalues = bl.design.eigenvalues;
  b.A_cl = A + B * law.K;
  if (HasFeedforward(design.scheme)) {
    // u = K e - B1^-1 d_f: the feedforward enters the control directly (control_law.h).
    const Eigen::Matrix2d B1 = B.topRows(2);
    b.feedforward_gain = -B1.inverse();
    b.E_cl = B * b.feedforward_gain;
  }
  return true;
}

// The run of a built law: feedforward filter, trim and waves, the command and the start (the
// linear steady state under the start's disturbance when trimmed).
void SetUpRun(const SuboffModel& model, const SeaCase& sea, const Design& design,
              const Protocol& protocol, std::optional<double> periscope_depth_ft, BuiltScheme& b) {
  sim::Problem& p = b.problem;
  if (HasFeedforward(design.scheme)) {
    p.feedforward.kind = sim::FeedforwardKind::kFilteredDisturbanceGain;
    p.feedforward.gain = b.feedforward_gain;
    p.feedforward.cutoff_rad_s = design.w_co_rad_s;
    p.feedforward.filter_starts_at_disturbance = true;
  }
  const SeaStructure& st = sea.spec.structure;  // issue 20, docs/sea_study.md
  std::optional<double> fixed_suction_depth_ft;
  if (st.suction_depth == SuctionDepth::kAtCommand)  // H2
    fixed_suction_depth_ft = periscope_depth_ft.value_or(protocol.z_cmd_ft);
  auto source = std::make_shared<const TrimWaveDisturbance>(
      model, sea.field, design.trim, sea.spec.scales, protocol.envelope_pitch_deg,
      fixed_suction_depth_ft);
  p.disturbance = source;
  if (HasFeedforward(design.scheme) && st.feedforward_input == FeedforwardInput::kSteady)  // H3: trim and mean suction only
    p.feedforward.input = std::make_shared<const TrimWaveDisturbance>(
        model, sea.field, design.trim, WaveScales{0.0, sea.spec.scales.suction},
        protocol.envelope_pitch_deg, fixed_suction_depth_ft);
  if (st.law_measures == LawMeasures::kWaterRelative && sea.field)  // H1
    p.water_motion = std::make_shared<const WaterMotion>(sea.field, sea.spec.scales.first_order,
                                                         protocol.envelope_pitch_deg);
  p.control_hold_s = st.control_hold_s;                                          // H4
  p.plane_rate_limit_rad_s = st.plane_rate_limit_deg_s * units::kDegToRad;      // H5
  p.depth_commands = {sim::DepthCommand{0.0, protocol.z_cmd_ft}};
  p.initial_plant = {0.0, 0.0, 0.0, protocol.z_cmd_ft, 0.0};
  p.initial_integral_ft_s = 0.0;
  if (protocol.start != StartCondition::kTrimmed) return;
  const Eigen::Vector2d d0 = source->SteadyAccelerations(protocol.z_cmd_ft, 0.0);
  if (const auto e = LinearSteadyError(b, d0)) {
    p.initial_plant = {(*e)(kW), 0.0, (*e)(kTheta), protocol.z_cmd_ft + (*e)(kZ), 0.0};
    if (HasIntegral(design.scheme)) p.initial_integral_ft_s = (*e)(4);
  } else {
    b.message = "linear loop singular: started at rest. ";
  }
}

}  // namespace

BuiltScheme BuildScheme(const SuboffModel& model, const SeaCase& sea, const Design& design,
                        const Protocol& protocol, std::optional<double> periscope_depth_ft) {
  if (const std::string why = protocol.Validate(); !why.empty())
    return Fail(EvalStatus::kInvalidInput, why);
  if (const std::string why = sea.spec.Validate(); !why.empty())
    return Fail(EvalStatus::kInvalidInput, why);
  if (const std::string why = DesignInputError(design); !why.empty())
    return Fail(EvalStatus::kInvalidInput, why);
  const Scheme sc = design.scheme;
  const bool integral = HasIntegral(sc);
  const int n = integral ? 5 : 4;
  const std::vector<int> planes = {kBow, kStern};
  const Eigen::MatrixXd A = design::DesignA(model, integral);
  const Eigen::MatrixXd B = design::DesignB(model, planes, integral);
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, 2);
  E(0, 0) = 1.0;
  E(1, 1) = 1.0;

  BuiltScheme b;
  b.problem.model = model;
  ControlLaw& law = b.problem.law;
  law.name = ToString(sc);
  law.planes = planes;
  law.delta_max_rad = model.delta_max_rad;
  b.E_cl = Eigen::MatrixXd::Zero(n, 2);
  const bool built = IsSlidingMode(sc) ? SlidingModeLaw(A, B, E, design, b)
                                       : StateFeedbackLaw(model, A, B, design, b);
  if (!built) return b;
  SortEigenvalues(&b.eigenvalues);
  b.max_real_eigenvalue = MaxReal(b.eigenvalues);
  b.S = law.family == LawFamily::kSlidingMode && IsSlidingMode(sc) ? law.S : Eigen::MatrixXd();
  b.K = law.K;
  b.Ks = IsSlidingMode(sc) ? law.Ks : Eigen::MatrixXd();
  SetUpRun(model, sea, design, protocol, periscope_depth_ft, b);
  b.status = EvalStatus::kOk;
  return b;
}

sim::IntegratorOptions ProtocolIntegrator(const Protocol& protocol) {
  sim::IntegratorOptions o;
  o.t_end_s = protocol.t_end_s;
  o.sample_dt_s = protocol.sample_dt_s;
  o.rtol = protocol.rtol;
  o.atol = protocol.atol;
  o.max_step_s = protocol.max_step_s;
  o.max_steps = protocol.max_steps;
  o.initial_step_s = 0.05;
  return o;
}

Evaluation Evaluate(const SuboffModel& model, const SeaCase& sea, const Design& design,
                    const Protocol& protocol, bool keep_samples) {
  Evaluation ev;
  ev.plane_saturation_fraction = NAN;
  ev.metrics.mean_depth_ft = ev.metrics.rms_about_mean_ft = ev.metrics.rms_about_command_ft =
      ev.metrics.max_abs_about_mean_ft = ev.metrics.max_abs_about_command_ft = NAN;
  const BuiltScheme b = BuildScheme(model, sea, design, protocol);
  if (!b.ok()) {
    ev.status = b.status;
    ev.message = b.message;
    return ev;
  }
  ev.eigenvalues = b.eigenvalues;
  ev.max_real_eigenvalue = b.max_real_eigenvalue;
  ev.S = b.S;
  ev.K = b.K;
  ev.Ks = b.Ks;
  ev.feedforward_gain = b.feedforward_gain;

  const sim::IntegratorOptions o = ProtocolIntegrator(protocol);
  sim::SimulationResult r;
  try {
    r = sim::Simulate(b.problem, o);
  } catch (const std::invalid_argument& e) {
    ev.status = EvalStatus::kInvalidInput;
    ev.message = e.what();
    return ev;
  }
  ev.steps = r.steps;
  ev.rhs_evaluations = r.rhs_evaluations;
  const sim::Samples& s = r.samples;
  const double pitch_limit = protocol.envelope_pitch_deg / kRadToDeg;
  bool left = false;
  double t_left = 0.0;
  const double limit = model.delta_max_rad * (1.0 - 1e-9);
  std::size_t window = 0, saturated = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t_s[i] >= protocol.settle_s && s.t_s[i] <= protocol.t_end_s) {
      ++window;
      saturated += std::abs(s.delta_bow_rad[i]) >= limit || std::abs(s.delta_stern_rad[i]) >= limit;
    }
    ev.max_abs_theta_deg = std::max(ev.max_abs_theta_deg, std::abs(s.theta_rad[i]) * kRadToDeg);
    ev.max_abs_plane_rad = std::max(
        {ev.max_abs_plane_rad, std::abs(s.delta_bow_rad[i]), std::abs(s.delta_stern_rad[i])});
    if (!left && (std::abs(s.theta_rad[i]) >= pitch_limit ||
                  s.z_ft[i] <= protocol.envelope_min_depth_ft)) {
      left = true;
      t_left = s.t_s[i];
    }
  }
  ev.message = b.message;
  ev.survived_s = left ? t_left : (s.size() ? s.t_s.back() : 0.0);
  if (!r.ok()) {
    ev.status = EvalStatus::kSimulationFailed;
    ev.message += r.message;
  } else if (left) {
    ev.status = EvalStatus::kLeftEnvelope;
    ev.message += "left the model's range (|theta| >= " +
                  std::to_string(protocol.envelope_pitch_deg) + " deg or depth <= " +
                  std::to_string(protocol.envelope_min_depth_ft) + " ft) at t = " +
                  std::to_string(t_left) + " s.";
  } else {
    ev.metrics = sim::ComputeDepthMetrics(s, protocol.settle_s, protocol.t_end_s);
    ev.plane_saturation_fraction = window ? double(saturated) / double(window) : NAN;
    ev.message += r.message;
  }
  if (keep_samples) ev.samples = std::move(r.samples);
  return ev;
}

}  // namespace smc::periscope
