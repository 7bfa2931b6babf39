#pragma once
// Adaptive Dormand-Prince 4(5) integration with dense output, stepped by hand so
// that every accepted step can be checked before the next one is taken.
//
// The stepper is Boost.Odeint's runge_kutta_dopri5 (5th-order solution, embedded
// 4th-order error estimate, FSAL: 6 new right-hand-side evaluations per accepted
// step, 7 for the first) wrapped as a controlled dense-output stepper. A step is
// accepted when, for every component i,
//   |err_i| <= atol + rtol (|x_i| + dt |x_i'|)        (odeint's default error checker)
// and the state between step ends is the stepper's 4th-order Hermite-type
// interpolant (calc_state), sampled on a fixed grid of spacing sample_dt_s.
//
// Include this header only where a run is stepped (it pulls in Boost.Odeint);
// the options, statuses and grid live in integrator.h.
#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cstddef>
#include <utility>

#include "pipeline/common/cancellation.h"
#include "pipeline/simulate/integrator.h"

namespace smc::sim {

// Advances *x from t_from to t_to under x' = system(x, dxdt, t) (a callable
// void(const std::array<double, N>&, std::array<double, N>&, double)).
//  - Every grid time t_k in [t_from, t_to) with k >= *next_sample (and t_to itself
//    when sample_t_to; otherwise it belongs to the next segment) is passed to
//    sample(t_k, x(t_k)) in order, and *next_sample moves past it.
//  - guard(x) returns kOk or the failure a state represents (e.g. kPitchPast90Deg);
//    it is applied to the start state and to every step end (to x(t_to) for the last).
//  - The last step may run past t_to with the same system; x(t_to) comes from the
//    interpolant. Integrating a piecewise system segment by segment therefore never
//    evaluates a segment's right-hand side across its discontinuity.
// On kOk, *x = x(t_to). On a failure, *x is the last state that passed the finite
// check (for kNonFiniteState the state before the failing step) at t_stopped_s.
// Before every step it polls the process-wide cancel request (pipeline/common/cancellation.h)
// and throws smc::Cancelled when one was made (Ctrl-C in the Python module).
template <std::size_t N, class System, class Guard, class Sampler>
SegmentOutcome AdvanceDense(System&& system, std::array<double, N>* x, double t_from, double t_to,
                            const IntegratorOptions& options, const SampleGrid& grid,
                            bool sample_t_to, std::size_t* next_sample,
                            IntegrationCounters* counters, Guard&& guard, Sampler&& sample) {
  namespace odeint = boost::numeric::odeint;
  using State = std::array<double, N>;
  if (!AllFinite(*x)) return {RunStatus::kNonFiniteState, t_from};
  if (const RunStatus g = guard(*x); g != RunStatus::kOk) return {g, t_from};
  auto due = [&](double t_hi, bool inclusive) {
    if (*next_sample >= grid.size()) return false;
    const double t = grid.time(*next_sample);
    return inclusive ? t <= t_hi : t < t_hi;
  };
  if (!(t_to > t_from)) return {RunStatus::kOk, t_from};
  while (due(t_from, true)) {
    sample(grid.time(*next_sample), *x);
    ++*next_sample;
  }

  auto counted = [&system, counters](const State& s, State& ds, double t) {
    ++counters->rhs_evaluations;
    system(s, ds, t);
  };
  auto dense = odeint::make_dense_output(options.atol, options.rtol, options.max_step_s,
                                         odeint::runge_kutta_dopri5<State>());
  dense.initialize(*x, t_from, std::min(options.initial_step_s, t_to - t_from));
  const double min_step_s = options.min_step_s();
  State x_at;
  while (true) {
    ThrowIfCancelled();
    if (counters->steps >= options.max_steps) {
      *x = dense.current_state();
      return {RunStatus::kMaxStepsExceeded, dense.current_time()};
    }
    std::pair<double, double> span;
    try {
      span = dense.do_step(counted);
    } catch (const odeint::step_adjustment_error&) {  // 500 rejected trials in one step
      *x = dense.current_state();
      return {RunStatus::kStepSizeCollapse, dense.current_time()};
    }
    ++counters->steps;
    const bool last = span.second >= t_to;
    if (last) {
      dense.calc_state(t_to, x_at);
    } else {
      x_at = dense.current_state();
    }
    if (!AllFinite(x_at)) {
      *x = dense.previous_state();
      return {RunStatus::kNonFiniteState, span.first};
    }
    const double t_hi = last ? t_to : span.second;
    while (due(t_hi, !last || sample_t_to)) {
      State xs;
      dense.calc_state(grid.time(*next_sample), xs);
      sample(grid.time(*next_sample), xs);
      ++*next_sample;
    }
    *x = x_at;
    if (const RunStatus g = guard(x_at); g != RunStatus::kOk) return {g, t_hi};
    if (last) return {RunStatus::kOk, t_to};
    if (span.second - span.first < min_step_s) return {RunStatus::kStepSizeCollapse, t_hi};
  }
}

}  // namespace smc::sim
