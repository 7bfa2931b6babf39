#pragma once
// The parts of smc_depth, one function per source (module.cc calls them in this order).
#include <pybind11/pybind11.h>

namespace smc::py_binding {

void BindModel(pybind11::module_& m);     // bind_model.cc: Model, load_model
void BindDesign(pybind11::module_& m);    // bind_design.cc: Design, Law, design_utkin, lqr, ...
void BindSteady(pybind11::module_& m);    // bind_steady.cc: SteadyState, steady_state, eta_crit
void BindSimulate(pybind11::module_& m);  // bind_simulate.cc: Simulation, simulate
void BindScenario(pybind11::module_& m);  // bind_scenario.cc: _run_scenario, _ensemble

}  // namespace smc::py_binding

#include <memory>
#include <string>
#include <vector>

#include "pipeline/control/control_law.h"
#include "pipeline/design/utkin.h"

namespace smc::py_binding {

// smc_depth.Law: a control law of the stages (pipeline/control/control_law.h) and, when it was
// designed here, the design it came from.
struct Law {
  ControlLaw law;
  std::shared_ptr<const design::SurfaceDesign> design;  // null for a law given by its matrices
};

// "stern" / "bow" <-> smc::kStern / smc::kBow; InputError naming `key` otherwise.
std::vector<int> PlanesFrom(const pybind11::handle& names, const std::string& key);
pybind11::tuple PlaneNames(const std::vector<int>& planes);
// InputError (key "law") when the law cannot run (sizes of S, K, Ks, eta, phi, planes):
// the simulation stage's own check (sim::ValidateProblem).
void CheckLaw(const ControlLaw& law);

}  // namespace smc::py_binding
