#include "pipeline/simulate/simulate.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "pipeline/common/units.h"
#include "pipeline/simulate/advance_dense.h"

namespace smc::sim {
namespace {

std::string Shape(const Eigen::MatrixXd& m) {
  std::ostringstream out;
  out << m.rows() << " x " << m.cols();
  return out.str();
}

std::string SizeMismatch(const char* field, const Eigen::MatrixXd& m, long rows, long cols,
                         const char* meaning) {
  std::ostringstream out;
  out << "Problem." << field << " is " << Shape(m) << " but must be " << rows << " x " << cols
      << " (" << meaning << ").";
  return out.str();
}

struct LoopValues {
  double planes[2] = {0.0, 0.0};  // [bow, stern], clipped
  double sigma[2] = {0.0, 0.0};   // per control (sliding mode only)
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
};

// The control evaluation of the header, shared by the right-hand side and the samples.
void EvaluateLoop(const Problem& p, double t, double z_cmd, const SimState& x, bool want_sigma,
                  LoopValues* out) {
  out->d = p.disturbance->Accelerations(t, x.data());
  const double e[5] = {x[kW], x[kQ], x[kTheta], x[kZ] - z_cmd, x[kZIntegral]};
  const Feedforward& ff = p.feedforward;
  double offset[2] = {0.0, 0.0};
  const double* offset_ptr = nullptr;
  switch (ff.kind) {
    case FeedforwardKind::kNone:
      break;
    case FeedforwardKind::kConstantOffset:
      offset_ptr = ff.sigma_offset.data();
      break;
    case FeedforwardKind::kDisturbanceGain:
    case FeedforwardKind::kFilteredDisturbanceGain: {
      const bool filtered = ff.kind == FeedforwardKind::kFilteredDisturbanceGain;
      const double F = filtered ? x[kFdFiltered] : out->d[0];
      const double M = filtered ? x[kMdFiltered] : out->d[1];
      for (int j = 0; j < p.law.controls(); ++j) offset[j] = ff.gain(j, 0) * F + ff.gain(j, 1) * M;
      offset_ptr = offset;
      break;
    }
  }
  PlaneCommands(p.law, e, offset_ptr, out->planes);
  if (want_sigma && p.law.family == LawFamily::kSlidingMode)
    SlidingSurfaces(p.law, e, offset_ptr, out->sigma);
}

void ReserveSamples(const Problem& p, std::size_t n, Samples* s) {
  for (auto* v :
       {&s->t_s, &s->w_ft_s, &s->q_rad_s, &s->theta_rad, &s->z_ft, &s->x_e_ft, &s->z_cmd_ft,
        &s->delta_bow_rad, &s->delta_stern_rad, &s->F_d_ft_s2, &s->M_d_rad_s2})
    v->reserve(n);
  if (p.has_integral()) s->z_integral_ft_s.reserve(n);
  if (p.has_filter()) {
    s->F_d_filtered_ft_s2.reserve(n);
    s->M_d_filtered_rad_s2.reserve(n);
  }
  if (p.law.family == LawFamily::kSlidingMode)
    for (int j = 0; j < p.law.controls(); ++j) s->sigma[j].reserve(n);
}

void RecordSample(const Problem& p, double t, double z_cmd, const SimState& x, Samples* s) {
  LoopValues v;
  EvaluateLoop(p, t, z_cmd, x, true, &v);
  s->t_s.push_back(t);
  s->w_ft_s.push_back(x[kW]);
  s->q_rad_s.push_back(x[kQ]);
  s->theta_rad.push_back(x[kTheta]);
  s->z_ft.push_back(x[kZ]);
  s->x_e_ft.push_back(x[kXe]);
  s->z_cmd_ft.push_back(z_cmd);
  s->delta_bow_rad.push_back(v.planes[kBow]);
  s->delta_stern_rad.push_back(v.planes[kStern]);
  s->F_d_ft_s2.push_back(v.d[0]);
  s->M_d_rad_s2.push_back(v.d[1]);
  if (p.has_integral()) s->z_integral_ft_s.push_back(x[kZIntegral]);
  if (p.has_filter()) {
    s->F_d_filtered_ft_s2.push_back(x[kFdFiltered]);
    s->M_d_filtered_rad_s2.push_back(x[kMdFiltered]);
  }
  if (p.law.family == LawFamily::kSlidingMode)
    for (int j = 0; j < p.law.controls(); ++j) s->sigma[j].push_back(v.sigma[j]);
}

// Segment ends: 0, every command start inside (0, t_end), t_end.
std::vector<double> SegmentBounds(const Problem& p, double t_end) {
  std::vector<double> bounds = {0.0};
  for (const DepthCommand& c : p.depth_commands)
    if (c.t_start_s > bounds.back() && c.t_start_s < t_end) bounds.push_back(c.t_start_s);
  bounds.push_back(t_end);
  return bounds;
}

}  // namespace

double Problem::DepthCommandAt(double t_s) const {
  double z = depth_commands.front().z_cmd_ft;
  for (const DepthCommand& c : depth_commands)
    if (c.t_start_s <= t_s) z = c.z_cmd_ft;
  return z;
}

std::string ValidateProblem(const Problem& p) {
  const ControlLaw& law = p.law;
  const long n = law.states();
  const long m = law.controls();
  if (!p.disturbance)
    return "Problem.disturbance is empty; use ConstantDisturbance(0, 0) for none.";
  if (n != 4 && n != 5)
    return "Problem.law.K has " + std::to_string(n) +
           " columns but must have 4 ([w, q, theta, z]) or 5 (with zI).";
  if (m != 1 && m != 2)
    return "Problem.law.K has " + std::to_string(m) + " rows but must have 1 or 2 (controls).";
  if (static_cast<long>(law.planes.size()) != m)
    return "Problem.law.planes has " + std::to_string(law.planes.size()) +
           " entries but the law has " + std::to_string(m) + " controls.";
  for (int plane : law.planes)
    if (plane != kBow && plane != kStern)
      return "Problem.law.planes holds " + std::to_string(plane) +
             " but must hold 0 (bow) or 1 (stern).";
  if (m == 2 && law.planes[0] == law.planes[1])
    return "Problem.law.planes drives the same plane twice.";
  if (!(law.delta_max_rad > 0.0)) return "Problem.law.delta_max_rad must be > 0.";
  if (law.family == LawFamily::kSlidingMode) {
    if (law.S.rows() != n || law.S.cols() != m)
      return SizeMismatch("law.S", law.S, n, m, "states x controls");
    if (law.Ks.rows() != m || law.Ks.cols() != m)
      return SizeMismatch("law.Ks", law.Ks, m, m, "controls x controls");
    if (law.eta.size() != m) return SizeMismatch("law.eta", law.eta, m, 1, "one per control");
    if (law.phi.size() != m) return SizeMismatch("law.phi", law.phi, m, 1, "one per control");
    for (long j = 0; j < m; ++j)
      if (!(law.phi(j) > 0.0)) return "Problem.law.phi(" + std::to_string(j) + ") must be > 0.";
  }
  if (p.depth_commands.empty()) return "Problem.depth_commands is empty; give at least one entry.";
  for (std::size_t i = 0; i < p.depth_commands.size(); ++i) {
    const DepthCommand& c = p.depth_commands[i];
    if (!std::isfinite(c.t_start_s) || !std::isfinite(c.z_cmd_ft))
      return "Problem.depth_commands[" + std::to_string(i) + "] is not finite.";
    if (i > 0 && c.t_start_s < p.depth_commands[i - 1].t_start_s)
      return "Problem.depth_commands[" + std::to_string(i) + "].t_start_s is earlier than entry " +
             std::to_string(i - 1) + "; sort by start time.";
  }
  const Feedforward& ff = p.feedforward;
  if (ff.kind == FeedforwardKind::kConstantOffset && ff.sigma_offset.size() != m)
    return SizeMismatch("feedforward.sigma_offset", ff.sigma_offset, m, 1, "one per control");
  if ((ff.kind == FeedforwardKind::kDisturbanceGain ||
       ff.kind == FeedforwardKind::kFilteredDisturbanceGain) &&
      (ff.gain.rows() != m || ff.gain.cols() != 2))
    return SizeMismatch("feedforward.gain", ff.gain, m, 2, "controls x [F_d, M_d]");
  if (ff.kind == FeedforwardKind::kFilteredDisturbanceGain &&
      !(ff.cutoff_rad_s > 0.0 && std::isfinite(ff.cutoff_rad_s)))
    return "Problem.feedforward.cutoff_rad_s = " + std::to_string(ff.cutoff_rad_s) +
           " must satisfy 0 < w_co < inf.";
  return "";
}

std::string SimulationResult::BriefReport() const {
  std::ostringstream out;
  out << ToString(status) << ": " << message << " steps " << steps << ", rhs evaluations "
      << rhs_evaluations << ", samples " << samples.size() << ".";
  return out.str();
}

SimulationResult Simulate(const Problem& p, const IntegratorOptions& options) {
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument(why);
  if (const std::string why = ValidateProblem(p); !why.empty()) throw std::invalid_argument(why);

  const SampleGrid grid(options.sample_dt_s, options.t_end_s);
  SimulationResult r;
  ReserveSamples(p, grid.size(), &r.samples);

  SimState x{};
  for (int i = 0; i < kPlantStates; ++i) x[i] = p.initial_plant[i];
  if (p.has_integral()) x[kZIntegral] = p.initial_integral_ft_s;
  if (p.has_filter() && p.feedforward.filter_starts_at_disturbance) {
    const Eigen::Vector2d d0 = p.disturbance->Accelerations(0.0, x.data());
    x[kFdFiltered] = d0[0];
    x[kMdFiltered] = d0[1];
  }

  const bool integral = p.has_integral();
  const bool filter = p.has_filter();
  const double w_co = p.feedforward.cutoff_rad_s;
  auto guard = [](const SimState& s) {
    return std::abs(s[kTheta]) >= 0.5 * std::numbers::pi ? RunStatus::kPitchPast90Deg
                                                         : RunStatus::kOk;
  };

  IntegrationCounters counters;
  std::size_t next_sample = 0;
  SegmentOutcome outcome;
  const std::vector<double> bounds = SegmentBounds(p, options.t_end_s);
  for (std::size_t seg = 0; seg + 1 < bounds.size(); ++seg) {
    const double z_cmd = p.DepthCommandAt(bounds[seg]);
    auto rhs = [&](const SimState& s, SimState& ds, double t) {
      LoopValues v;
      EvaluateLoop(p, t, z_cmd, s, false, &v);
      VerticalPlaneDerivatives(p.model, s.data(), v.planes, v.d.data(), ds.data());
      ds[kZIntegral] = integral ? s[kZ] - z_cmd : 0.0;                    // Eq. 194, 230
      ds[kFdFiltered] = filter ? w_co * (v.d[0] - s[kFdFiltered]) : 0.0;  // Eq. 222-227
      ds[kMdFiltered] = filter ? w_co * (v.d[1] - s[kMdFiltered]) : 0.0;
    };
    auto sample = [&](double t, const SimState& s) { RecordSample(p, t, z_cmd, s, &r.samples); };
    const bool final_segment = seg + 2 == bounds.size();
    outcome = AdvanceDense(rhs, &x, bounds[seg], bounds[seg + 1], options, grid, final_segment,
                           &next_sample, &counters, guard, sample);
    if (outcome.status != RunStatus::kOk) break;
  }

  r.status = outcome.status;
  r.t_stopped_s = outcome.t_stopped_s;
  r.steps = counters.steps;
  r.rhs_evaluations = counters.rhs_evaluations;
  r.final_state = x;
  std::ostringstream msg;
  msg.precision(6);
  switch (r.status) {
    case RunStatus::kOk:
      msg << "reached t = " << r.t_stopped_s << " s.";
      break;
    case RunStatus::kNonFiniteState:
      msg << "the state became non-finite after t = " << r.t_stopped_s << " s.";
      break;
    case RunStatus::kPitchPast90Deg:
      msg << "|theta| = " << std::abs(x[kTheta]) * units::kRadToDeg
          << " deg reached 90 deg at t = " << r.t_stopped_s << " s.";
      break;
    case RunStatus::kStepSizeCollapse:
      msg << "the step fell below " << options.min_step_s() << " s at t = " << r.t_stopped_s
          << " s.";
      break;
    case RunStatus::kMaxStepsExceeded:
      msg << options.max_steps << " steps taken by t = " << r.t_stopped_s << " s.";
      break;
  }
  r.message = msg.str();
  return r;
}

}  // namespace smc::sim
