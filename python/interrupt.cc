#include "python/interrupt.h"

#include <Python.h>
#include <pybind11/pybind11.h>

#include <csignal>
#include <mutex>

#include "pipeline/common/cancellation.h"

namespace smc::py_binding {
namespace {

std::mutex sections_mutex;
int open_sections = 0;
bool installed = false;
struct sigaction python_action;  // what SIGINT did before the first section

extern "C" void OnInterrupt(int) {
  RequestCancel();               // lock-free atomic store
  PyErr_SetInterruptEx(SIGINT);  // async-signal-safe: Python's handler runs later
}

}  // namespace

Interruptible::Interruptible() {
  const std::lock_guard<std::mutex> lock(sections_mutex);
  if (open_sections++ > 0) return;
  ClearCancel();
  struct sigaction current;
  if (sigaction(SIGINT, nullptr, &current) != 0) return;
  // A program that ignores SIGINT (signal.SIG_IGN) keeps ignoring it.
  if (!(current.sa_flags & SA_SIGINFO) && current.sa_handler == SIG_IGN) return;
  struct sigaction ours {};
  ours.sa_handler = OnInterrupt;
  sigemptyset(&ours.sa_mask);
  ours.sa_flags = 0;
  installed = sigaction(SIGINT, &ours, &python_action) == 0;
}

Interruptible::~Interruptible() {
  const std::lock_guard<std::mutex> lock(sections_mutex);
  if (--open_sections > 0) return;
  if (installed) sigaction(SIGINT, &python_action, nullptr);
  installed = false;
}

void RaiseInterrupted() {
  ClearCancel();
  if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw pybind11::error_already_set();
}

}  // namespace smc::py_binding
