#pragma once
// Disturbance accelerations [F_d (ft/s^2, heave, down positive), M_d (rad/s^2, pitch,
// bow up positive)] entering the dynamics as F_d cos(theta), M_d cos(theta)
// (Eq. 169-170, 204-205). A source may depend on time and on the plant state
// (a wave force depends on depth and pitch, docs/rebuilt.md).
#include <Eigen/Dense>

namespace smc::sim {

// Immutable: Accelerations must be a pure function of its arguments, so that one
// source can be shared by runs in parallel and give the same numbers as one run.
class DisturbanceSource {
 public:
  virtual ~DisturbanceSource() = default;
  // plant_state points to [w, q, theta, z, x_e].
  virtual Eigen::Vector2d Accelerations(double t_s, const double* plant_state) const = 0;
};

// The water's own motion along the hull, [heave velocity (ft/s, down positive), pitch rate
// (rad/s, bow up positive)], for a law that measures the boat's velocities relative to the water
// rather than to the earth (issue 20, hypothesis H1 of docs/sea_study.md). Immutable, as above.
class WaterMotionSource {
 public:
  virtual ~WaterMotionSource() = default;
  // plant_state points to [w, q, theta, z, x_e].
  virtual Eigen::Vector2d WaterVelocity(double t_s, const double* plant_state) const = 0;
};

class ConstantDisturbance final : public DisturbanceSource {
 public:
  ConstantDisturbance(double F_d_ft_s2, double M_d_rad_s2) : d_(F_d_ft_s2, M_d_rad_s2) {}
  Eigen::Vector2d Accelerations(double, const double*) const override { return d_; }
  const Eigen::Vector2d& value() const { return d_; }  // [F_d, M_d]

 private:
  Eigen::Vector2d d_;
};

}  // namespace smc::sim
