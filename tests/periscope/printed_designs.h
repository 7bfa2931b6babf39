#pragma once
// Test data: the chapter's printed initial designs (Table 15-17 initial S_lower of the
// ss3_head column, eta 0.05/0.05, phi 1/1, H/F 20/0, w_co 0.25; full state Q = diag(100, 100,
// 100, 1), Q55 = 0.001, R = I). The pipeline itself takes its designs from the scenarios.
#include "pipeline/periscope/evaluate.h"

namespace smc::periscope {

inline Design PrintedInitialDesign(Scheme scheme) {
  Design d = EmptyDesign(scheme);
  if (scheme == Scheme::kSmcIntegral) {
    d.S_lower << -0.1038, 1.7582, 0.0179, -0.1038, 0.0005, -0.0031;  // Table 17 initial
  } else if (IsSlidingMode(scheme)) {
    d.S_lower << -0.0985, 1.7281, 0.0170, -0.0985;  // Eq. 216, Tables 15-16 initial
  } else {
    d.log10_Q = {2.0, 2.0, 2.0, 0.0};  // Q = diag(100, 100, 100, 1), as Eq. 215
    if (scheme == Scheme::kFullStateIntegral) d.log10_Q.push_back(-3.0);  // Q55 = 0.001
  }
  d.eta = {0.05, 0.05};
  d.phi = {1.0, 1.0};
  d.R_diag = {1.0, 1.0};
  d.trim = {20.0, 0.0};
  d.w_co_rad_s = 0.25;
  return d;
}

}  // namespace smc::periscope
