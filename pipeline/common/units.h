#pragma once
// Unit conversions shared by every stage (one definition; docs/model.md gives the units of
// each state). Angles are radians inside the code; degrees appear only in scenario keys and
// reports (names ending _deg).
#include <numbers>

namespace smc::units {

inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;  // degrees per radian
inline constexpr double kDegToRad = std::numbers::pi / 180.0;  // radians per degree
inline constexpr double kFeetPerMetre = 1.0 / 0.3048;            // international foot
// Standard gravity g0 = 9.80665 m/s^2 = 32.17405 ft/s^2, to the three decimals that the
// models file prints (hull.gravity_ft_s2); tests that need a g without a model use this one.
inline constexpr double kStandardGravityFtS2 = 32.174;

}  // namespace smc::units
