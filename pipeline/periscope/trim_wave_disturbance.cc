#include "pipeline/periscope/trim_wave_disturbance.h"

#include <algorithm>
#include <cmath>

#include "pipeline/common/units.h"

namespace smc::periscope {

Eigen::Vector2d TrimForceMoment(const SuboffModel& model, const TrimLoads& trim) {
  return {1000.0 * trim.heavy_klb, 1000.0 * trim.shift_aft_klb * model.trim_shift_lever_ft};
}

TrimWaveDisturbance::TrimWaveDisturbance(const SuboffModel& model,
                                         std::shared_ptr<const waves::WaveField> waves,
                                         const TrimLoads& trim, const WaveScales& scales,
                                         double envelope_pitch_deg,
                                         std::optional<double> fixed_suction_depth_ft)
    : inverse_inertia_(model.disturbance_inertia.inverse()),
      waves_(std::move(waves)),
      trim_(TrimForceMoment(model, trim)),
      scales_(scales),
      envelope_pitch_rad_(envelope_pitch_deg * units::kDegToRad) {
  if (waves_ && fixed_suction_depth_ft) {
    const waves::WaveLoads l = waves_->Loads(0.0, std::max(*fixed_suction_depth_ft, 0.0), 0.0);
    fixed_suction_ = true;
    suction_ = {l.suction_up_lb, l.suction_moment_bow_up_lb_ft};
  }
}

Eigen::Vector2d TrimWaveDisturbance::ForceMoment(double t_s, double depth_ft,
                                                 double theta_rad) const {
  Eigen::Vector2d fm = trim_;
  if (!waves_) return fm;
  const double d = std::max(depth_ft, 0.0);
  const double th = std::clamp(theta_rad, -envelope_pitch_rad_, envelope_pitch_rad_);
  const waves::WaveLoads l = waves_->Loads(t_s, d, th);
  if (fixed_suction_) {  // H2: the mean suction constant (its fluctuation, if any, still moves)
    fm(0) += scales_.first_order * l.force_down_lb -
             scales_.suction * (suction_(0) + l.suction_fluctuation_up_lb);
    fm(1) += scales_.first_order * l.moment_bow_up_lb_ft +
             scales_.suction * (suction_(1) + l.suction_fluctuation_moment_bow_up_lb_ft);
    return fm;
  }
  fm(0) += scales_.first_order * l.force_down_lb - scales_.suction * l.SecondOrderUpLb();
  fm(1) += scales_.first_order * l.moment_bow_up_lb_ft +
           scales_.suction * l.SecondOrderMomentBowUpLbFt();
  return fm;
}

Eigen::Vector2d TrimWaveDisturbance::Accelerations(double t_s, const double* x) const {
  return inverse_inertia_ * ForceMoment(t_s, x[kZ], x[kTheta]);
}

Eigen::Vector2d TrimWaveDisturbance::SteadyAccelerations(double depth_ft, double theta_rad) const {
  Eigen::Vector2d fm = trim_;
  if (waves_ && fixed_suction_) {
    fm(0) -= scales_.suction * suction_(0);
    fm(1) += scales_.suction * suction_(1);
  } else if (waves_) {
    const double d = std::max(depth_ft, 0.0);
    const double th = std::clamp(theta_rad, -envelope_pitch_rad_, envelope_pitch_rad_);
    const waves::WaveLoads l = waves_->Loads(0.0, d, th);
    fm(0) -= scales_.suction * l.suction_up_lb;
    fm(1) += scales_.suction * l.suction_moment_bow_up_lb_ft;
  }
  return inverse_inertia_ * fm;
}

}  // namespace smc::periscope
