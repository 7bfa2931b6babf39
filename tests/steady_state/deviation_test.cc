// Why the as-printed and consistent steady states part (deviation.h): the cause is a field,
// chosen by the quantity and the rows, never by a column's name; and a missing row is nullptr.
#include "pipeline/steady_state/deviation.h"

#include <gtest/gtest.h>

namespace smc::steady {
namespace {

Row Drifting(int sign_sigma, double zdot_ft_s) {
  Row r;
  r.status = SolveStatus::kSolved;
  r.drifting = true;
  r.sign_sigma = sign_sigma;
  r.zdot_ft_s = zdot_ft_s;
  return r;
}

TEST(Deviation, TheCauseFollowsTheQuantityAndTheBranch) {
  const Row settled_p{}, settled_c{};
  // The other saturated branch wins over the quantity.
  const Row p = Drifting(+1, -0.2), c = Drifting(-1, -0.2);
  EXPECT_EQ(WhyPart(Cell::kDelta, p, c, 0.01), PartsCause::kOtherSaturatedBranch);
  EXPECT_EQ(PartsWords(PartsCause::kOtherSaturatedBranch, p, c),
            "printed for sign(sigma) = 1, but the drift (z' < 0) drives sigma to -inf: the physically "
            "consistent steady state is the other saturated branch");
  EXPECT_EQ(WhyPart(Cell::kDelta, settled_p, settled_c, 0.01), PartsCause::kCosThetaOnForce);
  EXPECT_EQ(WhyPart(Cell::kDelta, settled_p, settled_c, 0.0), PartsCause::kDifferentEquations);
  EXPECT_EQ(WhyPart(Cell::kW, settled_p, settled_c, 0.0), PartsCause::kHeaveKinematics);
  EXPECT_EQ(WhyPart(Cell::kZdot, settled_p, settled_c, 0.0), PartsCause::kHeaveKinematics);
  EXPECT_EQ(WhyPart(Cell::kZ, settled_p, settled_c, 0.0), PartsCause::kDepthFollowsDelta);
  EXPECT_EQ(WhyPart(Cell::kTheta, settled_p, settled_c, 0.0), PartsCause::kDifferentEquations);
  Row tilted;
  tilted.theta_rad = 0.1;
  EXPECT_EQ(PartsWords(PartsCause::kCosThetaOnForce, tilted, settled_c),
            "Eq. 177 drops the cos(theta) on F_d that Eq. 169 has (cos 5.7 deg = 0.9950)");
}

TEST(Deviation, RowOfFindsTheModeOfARatioAndNothingElse) {
  Result r;
  for (Mode m : {Mode::kAsPrinted, Mode::kConsistent, Mode::kLinear}) {
    Row row;
    row.mode = m;
    r.rows.push_back(row);
  }
  ASSERT_NE(RowOf(r, 0, Mode::kLinear), nullptr);
  EXPECT_EQ(RowOf(r, 0, Mode::kLinear), &r.rows[2]);
  EXPECT_EQ(RowOf(r, 1, Mode::kAsPrinted), nullptr);  // no second ratio: no row, no abort
  r.rows.pop_back();
  EXPECT_EQ(RowOf(r, 0, Mode::kLinear), nullptr);
}

}  // namespace
}  // namespace smc::steady
