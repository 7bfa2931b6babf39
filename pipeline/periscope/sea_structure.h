#pragma once
// Structural options of the rebuilt sea (issue 20; the hypotheses H1-H7 of docs/sea_study.md
// about the parts of the thesis that are not in the seed). Each is off by default: the default
// SeaStructure is the rebuilt model as docs/rebuilt.md describes it. A structure belongs to a
// sea case (Case::structure), so that every law evaluated in that case meets the same sea.
//
//   H1 law_measures: water_relative    the law's w and q are taken relative to the water's
//        orbital motion along the hull (WaterMotion below), not to the earth;
//   H2 suction_depth: at_command       the mean suction force and moment are evaluated once at
//        the periscope-depth command and level trim, constant in time;
//   H3 feedforward_input: steady       the feedforward (Eq. 222-227) sees the trim and the mean
//        suction, not the first-order wave loads;
//   H4 control_hold_s: h               fixed-step Runge-Kutta 4 with the command held over h;
//   H5 plane_rate_limit_deg_s: r       the planes follow their commands at most r deg/s;
//   H6 sea_state_periods: pierson_moskowitz   the modal periods of the one-parameter
//        Pierson-Moskowitz spectrum, omega_p = 0.402 sqrt(g / Hs), with Bales's Hs;
//   H7 first_order_force: froude_krylov       the incident-pressure part of the first-order
//        force alone (half of Taylor's force for circular sections).
#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>

#include "pipeline/common/schema.h"
#include "pipeline/simulate/disturbance.h"
#include "pipeline/waves/sea_spectrum.h"
#include "pipeline/waves/wave_field.h"

namespace smc::periscope {

enum class LawMeasures { kEarth, kWaterRelative };
enum class SuctionDepth { kInstantaneous, kAtCommand };
enum class FeedforwardInput { kTotal, kSteady };
enum class SeaStatePeriods { kBales1983, kPiersonMoskowitz };
enum class FirstOrderForce { kTaylor, kFroudeKrylov };

const char* ToString(LawMeasures v);       // earth | water_relative
const char* ToString(SuctionDepth v);      // instantaneous | at_command
const char* ToString(FeedforwardInput v);  // total | steady
const char* ToString(SeaStatePeriods v);   // bales_1983 | pierson_moskowitz
const char* ToString(FirstOrderForce v);   // taylor | froude_krylov

// The scenario spellings of the choices (the schema's names, and ToString's).
const schema::Names<LawMeasures>& LawMeasuresNames();
const schema::Names<SuctionDepth>& SuctionDepthNames();
const schema::Names<FeedforwardInput>& FeedforwardInputNames();
const schema::Names<SeaStatePeriods>& SeaStatePeriodsNames();
const schema::Names<FirstOrderForce>& FirstOrderForceNames();

struct SeaStructure {
  LawMeasures law_measures = LawMeasures::kEarth;                   // H1
  SuctionDepth suction_depth = SuctionDepth::kInstantaneous;        // H2
  FeedforwardInput feedforward_input = FeedforwardInput::kTotal;    // H3
  double control_hold_s = 0.0;                                      // H4; 0: continuous
  double plane_rate_limit_deg_s = 0.0;                              // H5; 0: none
  SeaStatePeriods sea_state_periods = SeaStatePeriods::kBales1983;  // H6
  FirstOrderForce first_order_force = FirstOrderForce::kTaylor;     // H7

  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;
  bool IsBaseline() const;
  // The options that differ from the baseline, "key: value; key: value" in the order above,
  // or "baseline" (the report's words).
  std::string Describe() const;

  // The one field list (pipeline/common/schema.h): rules, the `structure:` map of a scenario's
  // `waves` section (every key optional), cache key, JSON.
  static constexpr const char* kSchemaName = "SeaStructure";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Choice("law_measures", &law_measures, LawMeasuresNames());
    a->Choice("suction_depth", &suction_depth, SuctionDepthNames());
    a->Choice("feedforward_input", &feedforward_input, FeedforwardInputNames());
    a->Visit("control_hold_s", &control_hold_s,
             Check([&] { return control_hold_s >= 0.0 && control_hold_s <= 5.0; },
                   "a hold in s in [0, 5] (0: the continuous law)"));
    a->Visit("plane_rate_limit_deg_s", &plane_rate_limit_deg_s,
             Check([&] { return plane_rate_limit_deg_s >= 0.0 && std::isfinite(plane_rate_limit_deg_s); },
                   "a finite rate in deg/s >= 0 (0: none)"));
    a->Choice("sea_state_periods", &sea_state_periods, SeaStatePeriodsNames());
    a->Choice("first_order_force", &first_order_force, FirstOrderForceNames());
  }
};

// Sea state 3 or 4 with the periods of the structure (Bales 1983, or Pierson-Moskowitz with
// Bales's Hs); throws std::invalid_argument as waves::SeaStateByNumber.
waves::SeaState SeaStateOf(int number, SeaStatePeriods periods);

// H1: the water's motion along the hull at the boat's depth and pitch, from the case's wave field
// (the volume-weighted vertical orbital velocity, and its first moment over the second moment
// of the volume about the centre of buoyancy for the rotation; WaveField::Orbital), scaled by
// the first-order scale of the case, as [w (down), q (bow up)]. The depth is clamped at 0 and
// the pitch to +-envelope_pitch_deg, as TrimWaveDisturbance does.
class WaterMotion final : public sim::WaterMotionSource {
 public:
  WaterMotion(std::shared_ptr<const waves::WaveField> field, double first_order_scale,
              double envelope_pitch_deg);
  Eigen::Vector2d WaterVelocity(double t_s, const double* plant_state) const override;

 private:
  std::shared_ptr<const waves::WaveField> field_;
  double scale_;
  double envelope_pitch_rad_;
};

}  // namespace smc::periscope
