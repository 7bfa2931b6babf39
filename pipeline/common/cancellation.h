#pragma once
// Cooperative cancellation of long computations: one process-wide request, set from a
// signal handler (the Python module turns Ctrl-C into it while a call runs with the GIL
// released, python/interrupt.h), and polled by the long loops between units of work:
//   the integrator between accepted steps (pipeline/simulate/advance_dense.h),
//   the ensemble before each member (pipeline/ensemble/ensemble.cc RunMember).
// A loop that sees the request throws Cancelled, which unwinds to the caller that asked
// (through ParallelMap's threads, which rethrow it). The command line never sets it, so for
// smc_repro the checks are one relaxed atomic load each and change no number.
#include <stdexcept>

namespace smc {

class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("the computation was cancelled (interrupt)") {}
};

// Async-signal-safe (a lock-free atomic store): may be called from a signal handler.
void RequestCancel() noexcept;
void ClearCancel() noexcept;
bool CancelRequested() noexcept;

// The check of the long loops: throws Cancelled when a cancel was requested.
inline void ThrowIfCancelled() {
  if (CancelRequested()) throw Cancelled();
}

}  // namespace smc
