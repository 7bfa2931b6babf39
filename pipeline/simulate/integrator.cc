#include "pipeline/simulate/integrator.h"

#include <sstream>

namespace smc::sim {
namespace {

std::string Broken(const char* field, double value, const char* constraint) {
  std::ostringstream out;
  out.precision(17);
  out << "IntegratorOptions." << field << " = " << value << " must satisfy " << constraint << ".";
  return out.str();
}

}  // namespace

std::string IntegratorOptions::Validate() const {
  // Written as !(ok) so that NaN fails every check.
  if (!(t_end_s > 0.0 && std::isfinite(t_end_s)))
    return Broken("t_end_s", t_end_s, "0 < t_end_s < inf");
  if (!(sample_dt_s > 0.0 && std::isfinite(sample_dt_s)))
    return Broken("sample_dt_s", sample_dt_s, "0 < sample_dt_s < inf");
  if (!(rtol > 0.0 && rtol < 1.0)) return Broken("rtol", rtol, "0 < rtol < 1");
  if (!(atol > 0.0 && std::isfinite(atol))) return Broken("atol", atol, "0 < atol < inf");
  if (!(initial_step_s > 0.0 && initial_step_s <= t_end_s))
    return Broken("initial_step_s", initial_step_s, "0 < initial_step_s <= t_end_s");
  if (!(max_step_s >= 0.0 && std::isfinite(max_step_s)))
    return Broken("max_step_s", max_step_s, "max_step_s >= 0 (0 = no limit)");
  if (!(max_steps > 0)) return Broken("max_steps", static_cast<double>(max_steps), "max_steps > 0");
  if (!(min_step_relative > 0.0 && min_step_relative < 1.0))
    return Broken("min_step_relative", min_step_relative, "0 < min_step_relative < 1");
  return "";
}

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
