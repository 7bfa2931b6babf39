#include "pipeline/periscope/sea_structure.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pipeline/common/number_text.h"
#include "pipeline/common/units.h"

namespace smc::periscope {

const schema::Names<LawMeasures>& LawMeasuresNames() {
  static const schema::Names<LawMeasures> n = {{LawMeasures::kEarth, "earth"},
                                               {LawMeasures::kWaterRelative, "water_relative"}};
  return n;
}
const schema::Names<SuctionDepth>& SuctionDepthNames() {
  static const schema::Names<SuctionDepth> n = {{SuctionDepth::kInstantaneous, "instantaneous"},
                                                {SuctionDepth::kAtCommand, "at_command"}};
  return n;
}
const schema::Names<FeedforwardInput>& FeedforwardInputNames() {
  static const schema::Names<FeedforwardInput> n = {{FeedforwardInput::kTotal, "total"},
                                                    {FeedforwardInput::kSteady, "steady"}};
  return n;
}
const schema::Names<SeaStatePeriods>& SeaStatePeriodsNames() {
  static const schema::Names<SeaStatePeriods> n = {
      {SeaStatePeriods::kBales1983, "bales_1983"}, {SeaStatePeriods::kPiersonMoskowitz, "pierson_moskowitz"}};
  return n;
}
const schema::Names<FirstOrderForce>& FirstOrderForceNames() {
  static const schema::Names<FirstOrderForce> n = {{FirstOrderForce::kTaylor, "taylor"},
                                                   {FirstOrderForce::kFroudeKrylov, "froude_krylov"}};
  return n;
}

namespace {
template <class T>
const char* NameIn(const schema::Names<T>& names, T v) {
  for (const auto& [value, name] : names)
    if (value == v) return name;
  return "?";
}
}  // namespace

const char* ToString(LawMeasures v) { return NameIn(LawMeasuresNames(), v); }
const char* ToString(SuctionDepth v) { return NameIn(SuctionDepthNames(), v); }
const char* ToString(FeedforwardInput v) { return NameIn(FeedforwardInputNames(), v); }
const char* ToString(SeaStatePeriods v) { return NameIn(SeaStatePeriodsNames(), v); }
const char* ToString(FirstOrderForce v) { return NameIn(FirstOrderForceNames(), v); }

std::string SeaStructure::Validate() const { return schema::Validate(*this); }

bool SeaStructure::IsBaseline() const { return Describe() == "baseline"; }

std::string SeaStructure::Describe() const {
  std::ostringstream s;
  const char* sep = "";
  auto add = [&](const std::string& key, const std::string& value) {
    s << sep << key << ": " << value;
    sep = "; ";
  };
  if (law_measures != LawMeasures::kEarth) add("law_measures", ToString(law_measures));
  if (suction_depth != SuctionDepth::kInstantaneous) add("suction_depth", ToString(suction_depth));
  if (feedforward_input != FeedforwardInput::kTotal)
    add("feedforward_input", ToString(feedforward_input));
  if (control_hold_s > 0.0) add("control_hold_s", Num(control_hold_s, 6));
  if (plane_rate_limit_deg_s > 0.0) add("plane_rate_limit_deg_s", Num(plane_rate_limit_deg_s, 6));
  if (sea_state_periods != SeaStatePeriods::kBales1983)
    add("sea_state_periods", ToString(sea_state_periods));
  if (first_order_force != FirstOrderForce::kTaylor)
    add("first_order_force", ToString(first_order_force));
  const std::string out = s.str();
  return out.empty() ? "baseline" : out;
}

waves::SeaState SeaStateOf(int number, SeaStatePeriods periods) {
  waves::SeaState sea = waves::SeaStateByNumber(number);
  if (periods == SeaStatePeriods::kPiersonMoskowitz) {
    // Fully developed Pierson-Moskowitz: omega_p = 0.877 g / U and Hs = 0.21 U^2 / g give
    // omega_p = 0.877 sqrt(0.21) sqrt(g / Hs) = 0.402 sqrt(g / Hs) (SI).
    constexpr double kGravityM = 9.80665;
    const double omega_p = 0.877 * std::sqrt(0.21) * std::sqrt(kGravityM / sea.hs_m);
    sea.modal_period_s = 2.0 * waves::kPi / omega_p;
  }
  return sea;
}

WaterMotion::WaterMotion(std::shared_ptr<const waves::WaveField> field, double first_order_scale,
                         double envelope_pitch_deg)
    : field_(std::move(field)),
      scale_(first_order_scale),
      envelope_pitch_rad_(envelope_pitch_deg * units::kDegToRad) {
  if (!field_) throw std::invalid_argument("WaterMotion: a wave field is required.");
}

Eigen::Vector2d WaterMotion::WaterVelocity(double t_s, const double* x) const {
  const double d = std::max(x[kZ], 0.0);
  const double th = std::clamp(x[kTheta], -envelope_pitch_rad_, envelope_pitch_rad_);
  const waves::OrbitalMotion m = field_->Orbital(t_s, d, th);
  return {-scale_ * m.heave_up_ft_s, scale_ * m.pitch_bow_up_rad_s};  // w is down positive
}

}  // namespace smc::periscope
