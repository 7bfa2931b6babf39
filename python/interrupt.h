#pragma once
// Ctrl-C during a long call of smc_depth. The call releases the GIL and runs in C++; Python's
// own SIGINT handler would only note the signal for the interpreter, which does not run until
// the call returns. While an Interruptible section is alive, SIGINT instead requests the
// stages' cooperative cancel (pipeline/common/cancellation.h: the integrator polls it before
// every step, the ensemble before every member) and is passed on to Python
// (PyErr_SetInterruptEx), so that when the stage has unwound with smc::Cancelled the call
// raises what Python's handler makes of it: KeyboardInterrupt by default.
//
//   Interruptible guard;                       // with the GIL held
//   { py::gil_scoped_release free; ... }       // the long C++ work
// Sections may nest and may run on several Python threads: the first installs the handler,
// the last restores Python's. Nothing is installed outside the main interpreter thread's
// process-wide signal disposition, which is restored exactly.
#include <pybind11/pybind11.h>

#include "pipeline/common/cancellation.h"

namespace smc::py_binding {

class Interruptible {
 public:
  Interruptible();
  ~Interruptible();
  Interruptible(const Interruptible&) = delete;
  Interruptible& operator=(const Interruptible&) = delete;
};

// After a section ended in smc::Cancelled (GIL held): runs Python's signal handlers and
// raises their exception (KeyboardInterrupt), or KeyboardInterrupt when none raised.
[[noreturn]] void RaiseInterrupted();

// Runs `work` (C++ only: no Python object may be touched in it) with the GIL released and
// Ctrl-C turned into the stages' cancel; a cancelled run raises KeyboardInterrupt.
template <class Work>
auto Released(Work&& work) {
  Interruptible guard;
  try {
    pybind11::gil_scoped_release free;
    return work();
  } catch (const Cancelled&) {  // the GIL is held again here
    RaiseInterrupted();
  }
}

}  // namespace smc::py_binding
