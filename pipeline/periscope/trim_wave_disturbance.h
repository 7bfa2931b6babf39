#pragma once
// Disturbance of the periscope-depth problem (Eq. 204-205, docs/rebuilt.md): trim plus
// waves, as the accelerations [F_d, M_d] that the dynamics multiply by cos(theta).
//
// Signs: z is positive down, force positive down, moment positive bow up.
//   Trim (Chapter IV is not in the seed; rebuilt):
//     H klb heavy at the centre of buoyancy:     force_down = +1000 H lb, no moment;
//     F klb of ballast moved forward to aft:     moment     = +1000 F lever lb ft (bow up),
//     lever = model.trim_shift_lever_ft (an assumption stated in models/suboff_6kt.yaml).
//   Waves (smc::waves::WaveField, built once per case with unit scales and shared):
//     force_down = a F_z - b S_up,   moment = a M + b M_suction,
//     a = first_order_scale, b = suction_scale (the calibration of docs/rebuilt.md;
//     applied here, not in the WaveField, so that a calibration does not rebuild the field).
//   [F_d, M_d] = model.DisturbanceFromLoads(force_down, moment)  (inverse of the s. 8 inertia).
//
// Envelope: the wave loads are evaluated at the depth max(z, 0) and the pitch clamped to
// +-envelope_pitch_deg (inside the WaveField's table), so that a diverging design stays cheap
// (the table is 500 times faster than the quadrature beyond it) and finite. A run that reaches
// either bound has left the model's range; Evaluate reports it as a status.
#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <optional>

#include "models/suboff_model.h"
#include "pipeline/common/schema.h"
#include "pipeline/simulate/disturbance.h"
#include "pipeline/waves/wave_field.h"

namespace smc::periscope {

struct TrimLoads {
  double heavy_klb = 0.0;          // H, ballast added at the centre of buoyancy
  double shift_aft_klb = 0.0;      // F, ballast moved forward to aft

  static constexpr const char* kSchemaName = "TrimLoads";  // pipeline/common/schema.h
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("heavy_klb", &heavy_klb, Check([&] { return std::isfinite(heavy_klb); }, "a finite load in klb"));
    a->Visit("shift_aft_klb", &shift_aft_klb,
             Check([&] { return std::isfinite(shift_aft_klb); }, "a finite load in klb"));
  }
};

struct WaveScales {
  double first_order = 1.0;  // a
  double suction = 1.0;      // b

  static constexpr const char* kSchemaName = "WaveScales";  // pipeline/common/schema.h
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("first_order", &first_order,
             Check([&] { return first_order >= 0.0 && std::isfinite(first_order); }, "a finite scale >= 0"));
    a->Visit("suction", &suction,
             Check([&] { return suction >= 0.0 && std::isfinite(suction); }, "a finite scale >= 0"));
  }
};

// [force_down (lb), moment_bow_up (lb ft)] of the trim alone.
Eigen::Vector2d TrimForceMoment(const SuboffModel& model, const TrimLoads& trim);

class TrimWaveDisturbance final : public sim::DisturbanceSource {
 public:
  // waves may be null (trim only). Immutable and thread-safe.
  // fixed_suction_depth_ft (issue 20, H2 of docs/sea_study.md): when set, the suction force and
  // moment are those at that depth and level trim, constant; otherwise at the boat's depth and
  // pitch (the default).
  TrimWaveDisturbance(const SuboffModel& model, std::shared_ptr<const waves::WaveField> waves,
                      const TrimLoads& trim, const WaveScales& scales,
                      double envelope_pitch_deg = 30.0,
                      std::optional<double> fixed_suction_depth_ft = std::nullopt);
  Eigen::Vector2d Accelerations(double t_s, const double* plant_state) const override;
  // The net [force_down lb, moment_bow_up lb ft] behind Accelerations.
  Eigen::Vector2d ForceMoment(double t_s, double depth_ft, double theta_rad) const;
  // The steady part at (depth, theta): trim and suction, without the first-order waves.
  Eigen::Vector2d SteadyAccelerations(double depth_ft, double theta_rad) const;
  double envelope_pitch_rad() const { return envelope_pitch_rad_; }
  // What the source is composed of (the block diagram draws it, pipeline/diagram/).
  const waves::WaveField* waves() const { return waves_.get(); }  // null: trim only
  const WaveScales& scales() const { return scales_; }
  const Eigen::Vector2d& trim_force_moment() const { return trim_; }  // [lb down, lb ft bow up]

 private:
  Eigen::Matrix2d inverse_inertia_;
  std::shared_ptr<const waves::WaveField> waves_;
  Eigen::Vector2d trim_;
  WaveScales scales_;
  double envelope_pitch_rad_;
  bool fixed_suction_ = false;                                   // H2
  Eigen::Vector2d suction_ = Eigen::Vector2d::Zero();            // [up lb, bow up lb ft] when fixed
};

}  // namespace smc::periscope
