#pragma once
// The quiet NaN that stands for "not computed" (a metric of a run that diverged, an empty
// sample, a member that failed): one definition for every stage (docs/conventions.md says how
// a non-finite number is written).
#include <limits>

namespace smc {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace smc
