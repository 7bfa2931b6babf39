#include "pipeline/simulate/integrator.h"

namespace smc::sim {
std::string IntegratorOptions::Validate() const { return schema::Validate(*this); }

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kNonFiniteState:
      return "non-finite state";
    case RunStatus::kPitchPast90Deg:
      return "pitch past 90 deg";
    case RunStatus::kStepSizeCollapse:
      return "step size collapse";
    case RunStatus::kMaxStepsExceeded:
      return "max steps exceeded";
  }
  return "unknown status";
}

}  // namespace smc::sim
