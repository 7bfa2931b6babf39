#include "pipeline/simulate/simulate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "pipeline/common/units.h"
#include "pipeline/control/compact_law.h"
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
  double planes[2] = {0.0, 0.0};  // [bow, stern], commanded and clipped
  double sigma[2] = {0.0, 0.0};   // per control (sliding mode only)
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  Eigen::Vector2d d_in = Eigen::Vector2d::Zero();  // what the feedforward sees (gain kinds)
};

// The control evaluation of the header, shared by the right-hand side and the samples.
// `law` is p.law in fixed-size arrays (the same numbers as PlaneCommands(p.law, ...)).
void EvaluateLoop(const Problem& p, const CompactLaw& law, double t, double z_cmd,
                  const SimState& x, bool want_sigma, LoopValues* out) {
  out->d = p.disturbance->Accelerations(t, x.data());
  double w = x[kW], q = x[kQ];
  if (p.water_motion) {  // H1: velocities relative to the water
    const Eigen::Vector2d v = p.water_motion->WaterVelocity(t, x.data());
    w -= v[0];
    q -= v[1];
  }
  const double e[5] = {w, q, x[kTheta], x[kZ] - z_cmd, x[kZIntegral]};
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
      out->d_in = ff.input ? ff.input->Accelerations(t, x.data()) : out->d;
      const bool filtered = ff.kind == FeedforwardKind::kFilteredDisturbanceGain;
      const double F = filtered ? x[kFdFiltered] : out->d_in[0];
      const double M = filtered ? x[kMdFiltered] : out->d_in[1];
      for (int j = 0; j < p.law.controls(); ++j) offset[j] = ff.gain(j, 0) * F + ff.gain(j, 1) * M;
      offset_ptr = offset;
      break;
    }
  }
  law.PlaneCommands(e, offset_ptr, out->planes, want_sigma ? out->sigma : nullptr);
}

// The plane angles the plant feels: the rate-limited plane states (H5), else the held command
// (H4, `held` not null), else the command of this evaluation.
const double* PlantPlanes(const Problem& p, const SimState& x, const double* held,
                          const LoopValues& v) {
  if (p.has_plane_states()) return &x[kBowPlaneState];
  return held ? held : v.planes;
}

// The derivatives of the simulated state (plant, zI, filter, plane states).
void Derivatives(const Problem& p, const CompactLaw& law, double t, double z_cmd,
                 const SimState& s, const double* held, SimState& ds) {
  LoopValues v;
  EvaluateLoop(p, law, t, z_cmd, s, false, &v);
  VerticalPlaneDerivatives(p.model, s.data(), PlantPlanes(p, s, held, v), v.d.data(), ds.data());
  ds[kZIntegral] = p.has_integral() ? s[kZ] - z_cmd : 0.0;  // Eq. 194, 230
  const double w_co = p.feedforward.cutoff_rad_s;
  ds[kFdFiltered] = p.has_filter() ? w_co * (v.d_in[0] - s[kFdFiltered]) : 0.0;  // Eq. 222-227
  ds[kMdFiltered] = p.has_filter() ? w_co * (v.d_in[1] - s[kMdFiltered]) : 0.0;
  for (int j = 0; j < 2; ++j) {
    const int i = kBowPlaneState + j;
    if (!p.has_plane_states()) {
      ds[i] = 0.0;
      continue;
    }
    const double target = held ? held[j] : v.planes[j];
    const double r = p.plane_rate_limit_rad_s;
    ds[i] = std::clamp((target - s[i]) / p.plane_servo_time_constant_s, -r, r);  // H5
  }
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

void RecordSample(const Problem& p, const CompactLaw& law, double t, double z_cmd,
                  const SimState& x, const double* held, Samples* s) {
  LoopValues v;
  EvaluateLoop(p, law, t, z_cmd, x, true, &v);
  const double* planes = PlantPlanes(p, x, held, v);
  s->t_s.push_back(t);
  s->w_ft_s.push_back(x[kW]);
  s->q_rad_s.push_back(x[kQ]);
  s->theta_rad.push_back(x[kTheta]);
  s->z_ft.push_back(x[kZ]);
  s->x_e_ft.push_back(x[kXe]);
  s->z_cmd_ft.push_back(z_cmd);
  s->delta_bow_rad.push_back(planes[kBow]);
  s->delta_stern_rad.push_back(planes[kStern]);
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

// H4 (docs/sea_study.md): one command segment [t_from, t_to] by fixed-step classical
// Runge-Kutta 4 with the plane command held. The command is computed from the state at every
// t = k h (k integer) and at t_from, and held until the next; a step ends at the next of those
// times, the next sample time or t_to, so that every sample is a step end (exact, no
// interpolation). Samples, guard, counters and statuses as AdvanceDense (advance_dense.h).
template <class Guard>
SegmentOutcome AdvanceHeld(const Problem& p, const CompactLaw& law, double z_cmd, SimState* x,
                           double t_from, double t_to, const IntegratorOptions& options,
                           const SampleGrid& grid,
                           bool sample_t_to, std::size_t* next_sample,
                           IntegrationCounters* counters, Guard&& guard, Samples* samples) {
  if (!AllFinite(*x)) return {RunStatus::kNonFiniteState, t_from};
  if (const RunStatus g = guard(*x); g != RunStatus::kOk) return {g, t_from};
  const double h = p.control_hold_s;
  const double eps = 1e-9 * h;
  double held[2];
  auto hold = [&](double t) {
    LoopValues v;
    EvaluateLoop(p, law, t, z_cmd, *x, false, &v);
    held[0] = v.planes[0];
    held[1] = v.planes[1];
  };
  auto sample_due = [&](double t) {  // every grid time <= t (< t_to unless sample_t_to)
    while (*next_sample < grid.size()) {
      const double tk = grid.time(*next_sample);
      if (tk > t + eps || (!sample_t_to && tk >= t_to - eps)) break;
      RecordSample(p, law, tk, z_cmd, *x, held, samples);
      ++*next_sample;
    }
  };
  auto rhs = [&](const SimState& s, double t, SimState& ds) {
    ++counters->rhs_evaluations;
    Derivatives(p, law, t, z_cmd, s, held, ds);
  };
  double t = t_from;
  hold(t);
  long k_next = static_cast<long>(std::floor(t_from / h + 1e-9)) + 1;  // next hold time k h
  while (true) {
    sample_due(t);
    if (t >= t_to - eps) return {RunStatus::kOk, t_to};
    if (counters->steps >= options.max_steps) return {RunStatus::kMaxStepsExceeded, t};
    double t_next = std::min(static_cast<double>(k_next) * h, t_to);
    if (*next_sample < grid.size()) t_next = std::min(t_next, std::max(grid.time(*next_sample), t + eps));
    const double dt = t_next - t;
    SimState k1, k2, k3, k4, y;
    rhs(*x, t, k1);
    for (std::size_t i = 0; i < kSimStates; ++i) y[i] = (*x)[i] + 0.5 * dt * k1[i];
    rhs(y, t + 0.5 * dt, k2);
    for (std::size_t i = 0; i < kSimStates; ++i) y[i] = (*x)[i] + 0.5 * dt * k2[i];
    rhs(y, t + 0.5 * dt, k3);
    for (std::size_t i = 0; i < kSimStates; ++i) y[i] = (*x)[i] + dt * k3[i];
    rhs(y, t + dt, k4);
    for (std::size_t i = 0; i < kSimStates; ++i)
      y[i] = (*x)[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    ++counters->steps;
    if (!AllFinite(y)) return {RunStatus::kNonFiniteState, t};
    *x = y;
    t = t_next >= t_to - eps ? t_to : t_next;
    if (const RunStatus g = guard(*x); g != RunStatus::kOk) return {g, t};
    if (t >= static_cast<double>(k_next) * h - eps) {
      hold(t);
      ++k_next;
    }
  }
}

// One command segment of the continuous law by AdvanceDense, integrating the first N entries
// of the simulated state (N = kSimStates, or kPlantStates when nothing else moves). The
// entries past N have zero derivative, so they stay where *x holds them; leaving them out
// changes no number: their error terms are 0 in odeint's max-norm and the interpolant of a
// constant entry is that entry.
template <std::size_t N, class Guard>
SegmentOutcome AdvanceContinuous(const Problem& p, const CompactLaw& law, double z_cmd,
                                 SimState* x, double t_from, double t_to,
                                 const IntegratorOptions& options, const SampleGrid& grid,
                                 bool sample_t_to, std::size_t* next_sample,
                                 IntegrationCounters* counters, Guard&& guard, Samples* samples) {
  static_assert(N <= kSimStates);
  using State = std::array<double, N>;
  SimState full = *x;  // the entries past N, held for every widened evaluation
  auto widen = [&full](const State& s) -> const SimState& {
    std::copy(s.begin(), s.end(), full.begin());
    return full;
  };
  auto rhs = [&](const State& s, State& ds, double t) {
    SimState dfull;
    Derivatives(p, law, t, z_cmd, widen(s), nullptr, dfull);
    std::copy(dfull.begin(), dfull.begin() + N, ds.begin());
  };
  auto sample = [&](double t, const State& s) {
    RecordSample(p, law, t, z_cmd, widen(s), nullptr, samples);
  };
  auto guard_n = [&](const State& s) { return guard(widen(s)); };
  State y;
  std::copy(x->begin(), x->begin() + N, y.begin());
  const SegmentOutcome out = AdvanceDense(rhs, &y, t_from, t_to, options, grid, sample_t_to,
                                          next_sample, counters, guard_n, sample);
  std::copy(y.begin(), y.end(), x->begin());
  return out;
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
  if (!(p.control_hold_s >= 0.0 && std::isfinite(p.control_hold_s)))
    return "Problem.control_hold_s = " + std::to_string(p.control_hold_s) +
           " must be finite and >= 0 (0: the continuous law).";
  if (!(p.plane_rate_limit_rad_s >= 0.0 && std::isfinite(p.plane_rate_limit_rad_s)))
    return "Problem.plane_rate_limit_rad_s = " + std::to_string(p.plane_rate_limit_rad_s) +
           " must be finite and >= 0 (0: no rate limit).";
  if (!(p.plane_servo_time_constant_s > 0.0 && std::isfinite(p.plane_servo_time_constant_s)))
    return "Problem.plane_servo_time_constant_s = " +
           std::to_string(p.plane_servo_time_constant_s) + " must be finite and > 0.";
  return "";
}

std::string SimulationResult::BriefReport() const {
  std::ostringstream out;
  out << ToString(status) << ": " << message << " steps " << steps << ", rhs evaluations "
      << rhs_evaluations << ", samples " << samples.size() << ".";
  return out.str();
}

namespace {

// The sentence of SimulationResult::message: how the run ended and when (x: the final state).
std::string StopMessage(const SimulationResult& r, const SimState& x,
                        const IntegratorOptions& options) {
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
  return msg.str();
}

}  // namespace

SimulationResult Simulate(const Problem& p, const IntegratorOptions& options) {
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument(why);
  if (const std::string why = ValidateProblem(p); !why.empty()) throw std::invalid_argument(why);

  const SampleGrid grid(options.sample_dt_s, options.t_end_s);
  const CompactLaw law(p.law);  // after ValidateProblem: sizes within the fixed arrays
  SimulationResult r;
  ReserveSamples(p, grid.size(), &r.samples);

  SimState x{};
  for (int i = 0; i < kPlantStates; ++i) x[i] = p.initial_plant[i];
  if (p.has_integral()) x[kZIntegral] = p.initial_integral_ft_s;
  if (p.has_filter() && p.feedforward.filter_starts_at_disturbance) {
    const DisturbanceSource& in = p.feedforward.input ? *p.feedforward.input : *p.disturbance;
    const Eigen::Vector2d d0 = in.Accelerations(0.0, x.data());
    x[kFdFiltered] = d0[0];
    x[kMdFiltered] = d0[1];
  }
  if (p.has_plane_states()) {  // H5: the planes start where the law commands them
    LoopValues v;
    EvaluateLoop(p, law, 0.0, p.DepthCommandAt(0.0), x, false, &v);
    x[kBowPlaneState] = v.planes[kBow];
    x[kSternPlaneState] = v.planes[kStern];
  }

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
    const bool final_segment = seg + 2 == bounds.size();
    if (p.control_hold_s > 0.0) {
      outcome = AdvanceHeld(p, law, z_cmd, &x, bounds[seg], bounds[seg + 1], options, grid,
                            final_segment, &next_sample, &counters, guard, &r.samples);
    } else if (p.has_integral() || p.has_filter() || p.has_plane_states()) {
      outcome = AdvanceContinuous<kSimStates>(p, law, z_cmd, &x, bounds[seg], bounds[seg + 1],
                                              options, grid, final_segment, &next_sample,
                                              &counters, guard, &r.samples);
    } else {  // only the plant's states move: the integrator carries those alone
      outcome = AdvanceContinuous<kPlantStates>(p, law, z_cmd, &x, bounds[seg], bounds[seg + 1],
                                                options, grid, final_segment, &next_sample,
                                                &counters, guard, &r.samples);
    }
    if (outcome.status != RunStatus::kOk) break;
  }

  r.status = outcome.status;
  r.t_stopped_s = outcome.t_stopped_s;
  r.steps = counters.steps;
  r.rhs_evaluations = counters.rhs_evaluations;
  r.final_state = x;
  r.message = StopMessage(r, x, options);
  return r;
}

}  // namespace smc::sim
