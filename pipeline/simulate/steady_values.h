#pragma once
// The steady state of the stern-plane law at one switching gain, as the steady-state stage
// solves it (steady::Row), in the few numbers the simulate stage's checks and offsets need.
namespace smc::sim {

struct SteadyStateValues {
  double w_ft_s = 0.0, theta_rad = 0.0, delta_stern_rad = 0.0;  // q = 0 in a steady state
  double z_ft = 0.0;       // z_ss: Eq. 178 (settled) or Eq. 199 (integral, below eta_crit)
  double zdot_ft_s = 0.0;  // z'_ss below eta_crit (Eq. 184)
};

}  // namespace smc::sim
