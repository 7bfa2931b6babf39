// The Python module smc_depth (its compiled part, smc_depth._core): the stages, thin, with
// NumPy in and out (python/README.md; issue 23). The pure-Python package smc_depth re-exports
// it.
#include <glog/logging.h>
#include <pybind11/pybind11.h>

#include "python/bind_support.h"
#include "python/bindings.h"

namespace {

// glog (Ceres's log): errors only, to stderr, no log files, as for smc_repro; a process that
// initialised glog itself keeps its own settings.
void QuietCeresLog() {
  if (google::IsGoogleLoggingInitialized()) return;
  FLAGS_logtostderr = true;
  FLAGS_minloglevel = google::GLOG_FATAL;
  google::InitGoogleLogging("smc_depth");
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "smc_depth: the stages of the sliding mode depth-control pipeline (compiled part)";
  QuietCeresLog();
  smc::py_binding::RegisterErrors(m);
  smc::py_binding::BindModel(m);
  smc::py_binding::BindDesign(m);
  smc::py_binding::BindSteady(m);
  smc::py_binding::BindSimulate(m);
  smc::py_binding::BindScenario(m);
  m.attr("SOURCE_ROOT") = SMC_SOURCE_ROOT;
}
