#pragma once
// A ControlLaw of the double-precision simulator held in fixed-size arrays, built once per run:
// its PlaneCommands gives bit for bit the numbers of smc::PlaneCommands<double> (control_law.h;
// Eq. 129, 147, 149, 188) with the same operations in the same order, without the per-call
// Eigen indexing, std::vector lookups and sizes that made the generic template about a third of
// a Python simulate call. Ks(j, k) eta(k) is the same product the template forms, formed once.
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
      for (int k = 0; k < controls_; ++k) Ks_eta_[j][k] = law.Ks(j, k) * law.eta(k);
    }
  }

  // As smc::PlaneCommands<double>: planes_out = [bow, stern], clipped; sigma_out (may be
  // nullptr) receives sigma = S^T e + offset (sliding mode only).
  void PlaneCommands(const double* e, const double* offset, double* planes_out,
                     double* sigma_out) const {
    double sigma[2] = {0.0, 0.0};
    double u[2] = {0.0, 0.0};
    if (sliding_) SlidingSurfaces(e, offset, sigma);
    for (int j = 0; j < controls_; ++j) {
      double v = 0.0;
      for (int i = 0; i < states_; ++i) v += K_[j][i] * e[i];
      u[j] = v;
    }
    if (sliding_) {
      double sat[2] = {0.0, 0.0};
      for (int k = 0; k < controls_; ++k) sat[k] = SatSign(sigma[k] / phi_[k]);
      for (int j = 0; j < controls_; ++j) {
        double sw = 0.0;
        for (int k = 0; k < controls_; ++k) sw += Ks_eta_[j][k] * sat[k];
        u[j] += sw;
      }
    } else if (offset) {
      for (int j = 0; j < controls_; ++j) u[j] += offset[j];
    }
    planes_out[kBow] = 0.0;
    planes_out[kStern] = 0.0;
    for (int j = 0; j < controls_; ++j)
      planes_out[plane_of_control_[j]] = ClipPlane(u[j], delta_max_rad_);
    if (sigma_out && sliding_)
      for (int j = 0; j < controls_; ++j) sigma_out[j] = sigma[j];
  }

 private:
  void SlidingSurfaces(const double* e, const double* offset, double* sigma) const {
    for (int j = 0; j < controls_; ++j) {
      double s = offset ? offset[j] : 0.0;
      for (int i = 0; i < states_; ++i) s += S_column_[j][i] * e[i];
      sigma[j] = s;
    }
  }

  bool sliding_;
  int states_, controls_;  // 4 or 5; 1 or 2 (checked by ValidateProblem before a run)
  double delta_max_rad_;
  int plane_of_control_[2] = {kStern, kStern};
  double K_[2][5] = {};
  double S_column_[2][5] = {};  // S_column_[j] = column j of S
  double phi_[2] = {1.0, 1.0};
  double Ks_eta_[2][2] = {};
};

}  // namespace smc
