#pragma once
// `kind: steady_state` (Tables 13-14; scenarios/README.md): a stern-plane law under a
// constant disturbance, its steady states solved at each eta / eta_crit in three modes.
#include <vector>

#include "pipeline/scenario/common_spec.h"
#include "pipeline/scenario/kind.h"

namespace smc::scenario {

struct SteadyStateSpec {
  static constexpr Kind kKind = Kind::kSteadyState;
  ControllerSpec controller;  // one plane: [stern]
  Disturbance disturbance;
  std::vector<double> eta_over_eta_crit;
  int as_printed_sign_sigma = -1;  // the thesis's sign(sigma) on the saturated branch
};

// controller, disturbance, steady_state: {eta_over_eta_crit, as_printed_sign_sigma}.
template <>
SteadyStateSpec ParseSpec<SteadyStateSpec>(const Scenario& header, YamlMap& root);

}  // namespace smc::scenario
