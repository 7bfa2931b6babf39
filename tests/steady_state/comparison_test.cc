// Tables 13-14 against the published ones (comparison.h): the verdicts are fields, computed
// from the rows and the published table, and steady_report.h words them (a few golden texts).
#include "pipeline/steady_state/comparison.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/common/units.h"
#include "pipeline/steady_state/steady_report.h"

namespace smc::steady {
namespace {

const compare::Reference& Thesis() {
  static const compare::Reference ref(std::string(SMC_SOURCE_ROOT) + "/reference/thesis_tables.yaml");
  return ref;
}

EtaCrit Solved(double value) {
  EtaCrit c;
  c.value = value;
  c.status = SolveStatus::kSolved;
  return c;
}

// Table 14's printed row at eta / eta_crit = 0.5 (drifting, sign(sigma) = -1).
Row PrintedHalfRow(Mode mode, int sign_sigma) {
  Row r;
  r.mode = mode;
  r.eta_over_eta_crit = 0.5;
  r.status = SolveStatus::kSolved;
  r.drifting = true;
  r.sign_sigma = sign_sigma;
  r.w_ft_s = 1.4156;
  r.theta_rad = 2.9632 / units::kRadToDeg;
  r.z_ft = INFINITY;
  r.delta_rad = 0.2549;
  r.zdot_ft_s = 0.8902;
  return r;
}

Request HalfRequest() {
  Request rq;
  rq.F_d = 0.05;
  rq.eta_over_eta_crit = {0.5};
  return rq;
}

PublishedTable Table14(double tolerance) {
  PublishedTable pt{&Thesis(), "table14", {}};
  for (const char* key : {"eta_crit", "w_ss", "q_ss", "theta_ss_deg", "z_ss", "delta_ss", "zdot_ss"})
    pt.tolerance_percent[key] = tolerance;
  return pt;
}

TEST(SteadyComparison, EtaCritNoteIsAField) {
  const Request rq = HalfRequest();
  Result res;
  res.eta_crit_as_printed = Solved(0.0466);
  res.eta_crit_consistent = Solved(0.0466 * 0.86);  // 14 % off: the two part
  Comparison c = Compare(rq, res, RoundingResult{}, Table14(3.0));
  EXPECT_TRUE(c.eta_crit.as_printed.within);
  EXPECT_EQ(c.eta_crit.note, EtaCritNote::kPartsFollowsDelta);
  res.eta_crit_as_printed = Solved(0.0466 * 1.05);
  res.eta_crit_consistent = Solved(0.0466 * 1.06);  // both off, by about as much
  c = Compare(rq, res, RoundingResult{}, Table14(3.0));
  EXPECT_FALSE(c.eta_crit.as_printed.within);
  EXPECT_EQ(c.eta_crit.note, EtaCritNote::kConsistentOff);
  EXPECT_NE(EtaCritFlag(c.eta_crit).find("; the consistent eta_crit is 6"), std::string::npos);
  res.eta_crit_consistent = Solved(0.0466 * 1.04);
  c = Compare(rq, res, RoundingResult{}, Table14(10.0));
  EXPECT_EQ(c.eta_crit.note, EtaCritNote::kNone);
  EXPECT_EQ(EtaCritFlag(c.eta_crit), "ok");
}

TEST(SteadyComparison, TheOtherSaturatedBranchPartsWithItsCause) {
  const Request rq = HalfRequest();
  Result res;
  res.eta_crit_as_printed = res.eta_crit_consistent = Solved(0.0466);
  Row consistent = PrintedHalfRow(Mode::kConsistent, +1);
  consistent.theta_rad = 5.0 / units::kRadToDeg;
  res.rows = {PrintedHalfRow(Mode::kAsPrinted, -1), consistent, PrintedHalfRow(Mode::kLinear, -1)};
  const Comparison c = Compare(rq, res, RoundingResult{}, Table14(3.0));
  ASSERT_EQ(c.cells.size(), Columns().size());
  EXPECT_EQ(c.compared, 7);  // eta_crit and the six cells of the printed row
  EXPECT_EQ(c.exceeding, 0);
  for (const CellComparison& x : c.cells) {
    EXPECT_TRUE(x.cp.within) << x.column->key;
    EXPECT_EQ(x.parts, x.column->key == "theta_ss_deg") << x.column->key;
  }
  const CellComparison& theta = c.cells[2];
  EXPECT_EQ(theta.cause, PartsCause::kOtherSaturatedBranch);
  // Golden text: the flag words the cause.
  EXPECT_EQ(CellFlag(theta),
            "ok; PARTS from consistent: printed for sign(sigma) = -1, but the drift (z' > 0) drives "
            "sigma to +inf: the physically consistent steady state is the other saturated branch");
}

TEST(SteadyComparison, AMissingRowIsAFailedCellNeverAnAbort) {
  const Request rq = HalfRequest();
  Result res;  // no rows at all: an unexpected layout
  const Comparison c = Compare(rq, res, RoundingResult{}, Table14(3.0));
  ASSERT_EQ(c.cells.size(), Columns().size());
  for (const CellComparison& x : c.cells) {
    EXPECT_FALSE(x.as_printed->ok());
    EXPECT_TRUE(std::isnan(x.vp));
    EXPECT_FALSE(x.parts);
  }
  EXPECT_EQ(CellFlag(c.cells[0]).rfind("SOLVER FAILED: no row of this mode", 0), 0u);
}

}  // namespace
}  // namespace smc::steady
