#pragma once
#include <string>

#include "models/suboff_model.h"

namespace smc {

// Loads models/*.yaml strictly (unknown or missing keys, wrong sizes, non-finite
// numbers are InputError naming the file, key and line).
SuboffModel LoadModel(const std::string& path);

}  // namespace smc
