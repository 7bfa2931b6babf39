// Why the as-printed and the consistent steady states part (deviation.h).
#include "pipeline/steady_state/deviation.h"

#include <cmath>

#include "pipeline/common/number_text.h"
#include "pipeline/common/units.h"

namespace smc::steady {

PartsCause WhyPart(Cell cell, const Row& printed, const Row& consistent, double F_d_ft_s2) {
  if (printed.drifting && consistent.drifting && printed.sign_sigma != consistent.sign_sigma &&
      printed.sign_sigma != 0)
    return PartsCause::kOtherSaturatedBranch;
  if (cell == Cell::kDelta && F_d_ft_s2 != 0.0) return PartsCause::kCosThetaOnForce;
  if (cell == Cell::kZdot || cell == Cell::kW) return PartsCause::kHeaveKinematics;
  if (cell == Cell::kZ) return PartsCause::kDepthFollowsDelta;
  return PartsCause::kDifferentEquations;
}

std::string PartsWords(PartsCause cause, const Row& printed, const Row& consistent) {
  switch (cause) {
    case PartsCause::kOtherSaturatedBranch:
      return "printed for sign(sigma) = " + std::to_string(printed.sign_sigma) + ", but the drift (z' " +
             (consistent.zdot_ft_s > 0 ? "> 0" : "< 0") + ") drives sigma to " +
             (consistent.sign_sigma > 0 ? "+inf" : "-inf") +
             ": the physically consistent steady state is the other saturated branch";
    case PartsCause::kCosThetaOnForce:
      return "Eq. 177 drops the cos(theta) on F_d that Eq. 169 has (cos " +
             Fixed(printed.theta_rad * units::kRadToDeg, 1) + " deg = " + Fixed(std::cos(printed.theta_rad), 4) + ")";
    case PartsCause::kHeaveKinematics:
      return "Eq. 183 takes w = u tan(theta) + z' where Eq. 172 gives u tan(theta) + z'/cos(theta)";
    case PartsCause::kDepthFollowsDelta: return "z follows delta through the law (Eq. 178)";
    case PartsCause::kDifferentEquations: break;
  }
  return "the two modes solve different equations (see the mode notes)";
}

const Row* RowOf(const Result& result, std::size_t ratio, Mode mode) {
  for (std::size_t j = 3 * ratio; j < 3 * ratio + 3 && j < result.rows.size(); ++j)
    if (result.rows[j].mode == mode) return &result.rows[j];
  return nullptr;
}

}  // namespace smc::steady
