#pragma once
// Cheap periscope-depth set-ups shared by the tests of the optimisation, its replicates and
// the realisation spread (tests/periscope/): the 6-knot model, a 16-component sea with wave
// scales of the calibrated order, and short search and reporting protocols.
#include <string>

#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/periscope_case.h"
#include "tests/support/model_fixture.h"

namespace smc::test_support {

// Chapter case `index` (0 ss3_head ... 3 ss4_beam) with 16 components, seed base 1 and
// scales a = 5, b = 0.5.
inline periscope::SeaCase CheapSea(int index) {
  waves::RealisationOptions ro;
  ro.components = 16;
  periscope::SeaCase s = periscope::MakeSeaCase(Model6kt(), periscope::ChapterCases(ro, 1)[index]);
  s.spec.scales = {5.0, 0.5};
  return s;
}

// Searches over [50, 150] s at rtol 1e-4, reported at `reporting_rtol`, at most
// `max_evaluations` evaluations, eigenvalue bound -0.01.
inline periscope::OptimisationSetup CheapSetup(int max_evaluations, double reporting_rtol) {
  periscope::OptimisationSetup s;
  s.search.settle_s = 50.0;
  s.search.t_end_s = 150.0;
  s.search.rtol = 1e-4;
  s.reporting = s.search;
  s.reporting.rtol = reporting_rtol;
  s.options.max_evaluations = max_evaluations;
  s.max_real_eigenvalue = -0.01;
  return s;
}

}  // namespace smc::test_support
