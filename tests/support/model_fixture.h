#pragma once
// The 6-knot model of models/suboff_6kt.yaml, loaded once per test program and shared
// (immutable), and a quiet NaN: helpers that several test files need (one definition, so that
// the files also compile as one unity translation unit).
#include <limits>
#include <string>

#include "models/model_loader.h"

namespace smc::test_support {

inline const SuboffModel& Model6kt() {
  static const SuboffModel m = LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
  return m;
}

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace smc::test_support
