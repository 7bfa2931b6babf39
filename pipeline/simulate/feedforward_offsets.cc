// Feedforward offsets of the stern-plane law (feedforward_offsets.h, Eq. 189-193).
#include "pipeline/simulate/feedforward_offsets.h"

namespace smc::sim {

Feedforward FeedforwardOffset::ToFeedforward() const {
  Feedforward f;
  f.kind = kind;
  if (kind == FeedforwardKind::kConstantOffset) f.sigma_offset = Eigen::VectorXd::Constant(1, S_f);
  if (kind == FeedforwardKind::kDisturbanceGain) f.gain = G.transpose();
  return f;
}

double OffsetFromSettled(const ControlLaw& law, double eta_switch, const SteadyStateValues& s) {
  // Eq. 190
  return law.phi(0) * (s.delta_stern_rad - law.K(0, 0) * s.w_ft_s - law.K(0, 2) * s.theta_rad) /
             (law.Ks(0, 0) * eta_switch) -
         law.S(0, 0) * s.w_ft_s - law.S(2, 0) * s.theta_rad;
}

double SettledDepthWithOffset_ft(const ControlLaw& law, double eta_switch,
                                 const SteadyStateValues& s, double S_f) {
  // Eq. 178 with the offset, solved for z:
  // delta = K_w w + K_th theta + K_z z + Ks eta (S_w w + S_th theta + S_z z + S_f) / phi.
  const double Kw = law.K(0, 0), Kth = law.K(0, 2), Kz = law.K(0, 3);
  const double Sw = law.S(0, 0), Sth = law.S(2, 0), Sz = law.S(3, 0);
  const double g = law.Ks(0, 0) * eta_switch / law.phi(0);
  return (s.delta_stern_rad - Kw * s.w_ft_s - Kth * s.theta_rad -
          g * (Sw * s.w_ft_s + Sth * s.theta_rad + S_f)) /
         (Kz + g * Sz);
}

FeedforwardOffset NonlinearFeedforward(const ControlLaw& law, double eta_switch,
                                       const SteadyStateValues& settled) {
  FeedforwardOffset f;
  f.kind = FeedforwardKind::kConstantOffset;
  f.S_f = OffsetFromSettled(law, eta_switch, settled);
  f.z_settled_ft = 0.0;
  return f;
}

FeedforwardOffset LinearFeedforward(const ControlLaw& law, double eta_switch,
                                    const SteadyStateValues& unit_F,
                                    const SteadyStateValues& unit_M, double F_d_ft_s2,
                                    double M_d_rad_s2,
                                    const std::optional<SteadyStateValues>& settled) {
  FeedforwardOffset f;
  f.kind = FeedforwardKind::kDisturbanceGain;
  // Eq. 192-193: S_f per unit disturbance
  f.G = Eigen::Vector2d(OffsetFromSettled(law, eta_switch, unit_F),
                        OffsetFromSettled(law, eta_switch, unit_M));
  f.S_f = f.G.dot(Eigen::Vector2d(F_d_ft_s2, M_d_rad_s2));  // Eq. 191
  if (settled) f.z_settled_ft = SettledDepthWithOffset_ft(law, eta_switch, *settled, f.S_f);
  return f;
}

}  // namespace smc::sim
