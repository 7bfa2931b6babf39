#pragma once
// An unbounded optimisation variable, for the optimiser tests.
#include <optional>
#include <string>

#include "pipeline/optimise/optimiser.h"

namespace smc::test_support {

inline opt::Variable Free(const std::string& name, double initial, double scale = 1.0) {
  return opt::Variable{name, initial, scale, std::nullopt, std::nullopt};
}

}  // namespace smc::test_support
