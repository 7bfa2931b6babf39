#pragma once
// A ControlLaw of the double-precision simulator held in fixed-size arrays, built once per run:
// its PlaneCommands gives bit for bit the numbers of smc::PlaneCommands<double> (control_law.h;
// Eq. 129, 147, 149, 188) with the same operations in the same order, without the per-call
// Eigen indexing, std::vector lookups and sizes that made the generic template about a third of
// a Python simulate call. Ks(j, k) eta(k) is the same product the template forms, formed once;
// a power-of-two phi divides by multiplying with its exact inverse (the same rounded number).
#include <cmath>

#include "pipeline/control/control_law.h"

namespace smc {

class CompactLaw {
 public:
  explicit CompactLaw(const ControlLaw& law)
      : sliding_(law.family == LawFamily::kSlidingMode),
        states_(law.states()),
        controls_(law.controls()),
        delta_max_rad_(law.delta_max_rad) {
    for (int j = 0; j < controls_; ++j) {
      plane_of_control_[j] = law.planes[j];
      for (int i = 0; i < states_; ++i) K_[j][i] = law.K(j, i);
      if (!sliding_) continue;
      for (int i = 0; i < states_; ++i) S_column_[j][i] = law.S(i, j);
      phi_[j] = law.phi(j);
      phi_is_power_of_two_[j] = HasExactInverse(phi_[j]);
      inverse_phi_[j] = 1.0 / phi_[j];
      for (int k = 0; k < controls_; ++k) Ks_eta_[j][k] = law.Ks(j, k) * law.eta(k);
    }
  }

  // As smc::PlaneCommands<double>: planes_out = [bow, stern], clipped; sigma_out (may be
  // nullptr) receives sigma = S^T e + offset (sliding mode only).
  void PlaneCommands(const double* e, const double* offset, double* planes_out,
                     double* sigma_out) const {
    switch (states_ * 2 + controls_ - 9) {  // (4, 1) (4, 2) (5, 1) (5, 2) -> 0 1 2 3
      case 0: return Evaluate<4, 1>(e, offset, planes_out, sigma_out);
      case 1: return Evaluate<4, 2>(e, offset, planes_out, sigma_out);
      case 2: return Evaluate<5, 1>(e, offset, planes_out, sigma_out);
      default: return Evaluate<5, 2>(e, offset, planes_out, sigma_out);
    }
  }

 private:
  // The evaluation for `kStates` states and `kControls` controls, fixed at compile time so
  // that the loops unroll; the operations and their order are those of the generic template.
  template <int kStates, int kControls>
  void Evaluate(const double* e, const double* offset, double* planes_out,
                double* sigma_out) const {
    double sigma[2] = {0.0, 0.0};
    double u[2] = {0.0, 0.0};
    if (sliding_) {
      for (int j = 0; j < kControls; ++j) {
        double s = offset ? offset[j] : 0.0;
        for (int i = 0; i < kStates; ++i) s += S_column_[j][i] * e[i];
        sigma[j] = s;
      }
    }
    for (int j = 0; j < kControls; ++j) {
      double v = 0.0;
      for (int i = 0; i < kStates; ++i) v += K_[j][i] * e[i];
      u[j] = v;
    }
    if (sliding_) {
      double sat[2] = {0.0, 0.0};
      for (int k = 0; k < kControls; ++k)
        sat[k] = SatSign(phi_is_power_of_two_[k] ? sigma[k] * inverse_phi_[k] : sigma[k] / phi_[k]);
      for (int j = 0; j < kControls; ++j) {
        double sw = 0.0;
        for (int k = 0; k < kControls; ++k) sw += Ks_eta_[j][k] * sat[k];
        u[j] += sw;
      }
    } else if (offset) {
      for (int j = 0; j < kControls; ++j) u[j] += offset[j];
    }
    planes_out[kBow] = 0.0;
    planes_out[kStern] = 0.0;
    for (int j = 0; j < kControls; ++j)
      planes_out[plane_of_control_[j]] = ClipPlane(u[j], delta_max_rad_);
    if (sigma_out && sliding_)
      for (int j = 0; j < kControls; ++j) sigma_out[j] = sigma[j];
  }

  // phi = 2^k with 2^-k a normal number: sigma * 2^-k is the same correctly rounded number as
  // sigma / 2^k (both round the same real), without the division's latency (phi = 1 included).
  static bool HasExactInverse(double phi) {
    int exponent = 0;
    return std::frexp(phi, &exponent) == 0.5 && std::isnormal(1.0 / phi);
  }

  bool sliding_;
  int states_, controls_;  // 4 or 5; 1 or 2 (checked by ValidateProblem before a run)
  double delta_max_rad_;
  int plane_of_control_[2] = {kStern, kStern};
  double K_[2][5] = {};
  double S_column_[2][5] = {};  // S_column_[j] = column j of S
  double phi_[2] = {1.0, 1.0};
  bool phi_is_power_of_two_[2] = {true, true};
  double inverse_phi_[2] = {1.0, 1.0};
  double Ks_eta_[2][2] = {};
};

}  // namespace smc
