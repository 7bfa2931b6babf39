#pragma once
// Control laws of the chapter, as immutable data plus one templated evaluation
// (double for the simulator, ceres::Jet for the steady-state residuals).
//
// Sliding mode (Eq. 129, 149, 151, 196, 211-212):
//   sigma = S^T e + sigma_offset                 (e = x - x_cmd; offset = feedforward S_f, Eq. 189/222)
//   u     = K e + Ks diag(eta) satsign(sigma / phi)
//   satsign(s) = s for |s| <= 1, sign(s) otherwise (Eq. 147)
// State feedback: u = K e (Ks, eta unused).
// Each control drives one plane of the model; the result is clipped to +-delta_max (Eq. 188).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "models/suboff_model.h"

namespace smc {

enum class LawFamily { kSlidingMode, kStateFeedback };

struct ControlLaw {
  std::string name;
  LawFamily family = LawFamily::kSlidingMode;
  std::vector<int> planes;  // model plane (kBow/kStern) driven by each control
  Eigen::MatrixXd S;        // n x m, columns are the sliding surfaces (sliding mode only)
  Eigen::MatrixXd K;        // m x n linear feedback
  Eigen::MatrixXd Ks;       // m x m switching gain matrix, -(S^T B)^-1
  Eigen::VectorXd eta;      // m switching gain parameters
  Eigen::VectorXd phi;      // m boundary-layer thicknesses
  double delta_max_rad = 0.4;

  int states() const { return static_cast<int>(K.cols()); }   // 4, or 5 with zI
  int controls() const { return static_cast<int>(K.rows()); }
};

template <typename T>
T SatSign(const T& s) {  // Eq. 147
  if (s > T(1.0)) return T(1.0);
  if (s < T(-1.0)) return T(-1.0);
  return s;
}

// sigma = S^T e + offset (offset may be nullptr).
template <typename T>
void SlidingSurfaces(const ControlLaw& law, const T* e, const T* offset, T* sigma) {
  for (int j = 0; j < law.controls(); ++j) {
    T s = offset ? offset[j] : T(0.0);
    for (int i = 0; i < law.states(); ++i) s += T(law.S(i, j)) * e[i];
    sigma[j] = s;
  }
}

// Unclipped control vector, one entry per control, from the error state e and
// (sliding mode) the surface values sigma. switching_sign, if given, replaces
// satsign(sigma/phi) (the saturated steady-state branches of Eq. 180 and 198).
template <typename T>
void UnclippedControl(const ControlLaw& law, const T* e, const T* sigma, T* u,
                      const T* switching_override = nullptr) {
  const int m = law.controls();
  for (int j = 0; j < m; ++j) {
    T v(0.0);
    for (int i = 0; i < law.states(); ++i) v += T(law.K(j, i)) * e[i];
    u[j] = v;
  }
  if (law.family != LawFamily::kSlidingMode) return;
  for (int j = 0; j < m; ++j) {
    T sw(0.0);
    for (int k = 0; k < m; ++k) {
      const T sat = switching_override ? switching_override[k] : SatSign(sigma[k] / T(law.phi(k)));
      sw += T(law.Ks(j, k)) * T(law.eta(k)) * sat;
    }
    u[j] += sw;
  }
}

template <typename T>
T ClipPlane(const T& delta, double delta_max_rad) {
  if (delta > T(delta_max_rad)) return T(delta_max_rad);
  if (delta < T(-delta_max_rad)) return T(-delta_max_rad);
  return delta;
}

// Full evaluation: plane angles [bow, stern] (clipped) from the error state.
// `offset` is the feedforward: for sliding mode it enters inside the surfaces
// (S_f of Eq. 189, 222); for state feedback it is added to the control (u = K e + u_ff).
template <typename T>
void PlaneCommands(const ControlLaw& law, const T* e, const T* offset, T* planes_out) {
  T sigma[2] = {T(0.0), T(0.0)};
  T u[2] = {T(0.0), T(0.0)};
  if (law.family == LawFamily::kSlidingMode) SlidingSurfaces(law, e, offset, sigma);
  UnclippedControl(law, e, sigma, u);
  if (law.family == LawFamily::kStateFeedback && offset)
    for (int j = 0; j < law.controls(); ++j) u[j] += offset[j];
  planes_out[kBow] = T(0.0);
  planes_out[kStern] = T(0.0);
  for (int j = 0; j < law.controls(); ++j)
    planes_out[law.planes[j]] = ClipPlane(u[j], law.delta_max_rad);
}

}  // namespace smc
