#pragma once
// Why the as-printed and the consistent steady states part (Tables 13-14, docs/steady_states.md):
// the chapter's own closed forms (Eq. 174-184) against the full nonlinear equilibrium of Eq.
// 169-173 (Ceres), cell by cell. The cause is a field; PartsWords says it in the thesis's terms.
//   kOtherSaturatedBranch  both drift, but the printed row is for the other sign(sigma): the drift
//                          drives sigma to the other infinity (the consistent branch);
//   kCosThetaOnForce       delta: Eq. 177 drops the cos(theta) on F_d that Eq. 169 has;
//   kHeaveKinematics       w, z': Eq. 183 takes w = u tan(theta) + z' where Eq. 172 gives
//                          u tan(theta) + z'/cos(theta);
//   kDepthFollowsDelta     z follows delta through the law (Eq. 178);
//   kDifferentEquations    any other cell: the two modes solve different equations.
#include <optional>
#include <string>

#include "pipeline/steady_state/rounding.h"
#include "pipeline/steady_state/steady_state.h"

namespace smc::steady {

enum class PartsCause { kOtherSaturatedBranch, kCosThetaOnForce, kHeaveKinematics, kDepthFollowsDelta,
                        kDifferentEquations };

// The cause of a difference in `cell` between the as-printed and the consistent row of one eta
// (F_d the disturbance force, ft/s^2).
PartsCause WhyPart(Cell cell, const Row& printed, const Row& consistent, double F_d_ft_s2);

// The cause in one clause, with the numbers it rests on (sign(sigma), theta).
std::string PartsWords(PartsCause cause, const Row& printed, const Row& consistent);

// The row of `mode` among the three SolveAll returns for ratio index `ratio` (as printed,
// consistent, linear); nullptr when the result does not hold it.
const Row* RowOf(const Result& result, std::size_t ratio, Mode mode);

}  // namespace smc::steady
