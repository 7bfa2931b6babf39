// Tables 13-14 of the shipped scenarios against the published ones, as the steady-state stage
// compares them (comparison.h): a regression in any reproduced cell, rounding interval or
// explanation fails CI. The verdicts are asserted as fields; a few golden texts keep the words.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "pipeline/design/law_builder.h"
#include "pipeline/scenario/scenario.h"
#include "pipeline/scenario/steady_state_spec.h"
#include "pipeline/steady_state/comparison.h"
#include "pipeline/steady_state/steady_report.h"

namespace smc::steady {
namespace {

// One shipped table solved, its rounding intervals and its comparison (the comparison points
// at the result's rows, so the whole is built in place and kept for the test program).
struct Solved {
  scenario::Scenario s;
  Request rq;
  Result res;
  RoundingResult rounding;
  PublishedTable published;
  Comparison cmp;
};

const Solved& Table(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Solved>> cache;
  std::unique_ptr<Solved>& slot = cache[name];
  if (slot) return *slot;
  slot = std::make_unique<Solved>();
  Solved& t = *slot;
  t.s = scenario::LoadScenario(std::string(SMC_SOURCE_ROOT) + "/scenarios/" + name + ".yaml");
  const auto& spec = t.s.Spec<scenario::SteadyStateSpec>();
  design::LawRequest lr = spec.controller.law;
  lr.eta.assign(lr.planes.size(), 1.0);
  const design::BuiltLaw built = design::BuildLaw(t.s.model, lr);
  EXPECT_TRUE(built.ok) << built.message;
  t.rq = {t.s.model, built.law, spec.disturbance.F_d_ft_s2, spec.disturbance.M_d_rad_s2,
          spec.eta_over_eta_crit, spec.as_printed_sign_sigma};
  t.res = SolveAll(t.rq);
  const PrintedText text = ReadPrintedText(t.s.model_file, t.s.file, t.s.source_text.get());
  t.rounding = RoundingIntervals(t.rq, Mode::kAsPrinted, RoundedCoefficients(text, t.rq.law.planes.at(0)), 2);
  t.published = {&t.s.reference(), t.s.compare->table, t.s.compare->tolerance};
  t.cmp = Compare(t.rq, t.res, t.rounding, t.published);
  return t;
}

const CellComparison& CellAt(const Comparison& cmp, double ratio, const std::string& key) {
  for (const CellComparison& x : cmp.cells)
    if (x.ratio == ratio && x.column->key == key) return x;
  ADD_FAILURE() << "no cell " << key << " at " << ratio;
  return cmp.cells.front();
}

// Table 14, eta = 0, z': 3.03 % as printed. The linear law alone (no switching term) with the
// printed coefficients gives 0.6147 against 0.5966; no reading of the printed K or of Eq.
// 177/183 closes it (reports/table14/table.md), but the rounding of the printed coefficients
// does. Pinned so that it can neither grow nor vanish unnoticed.
bool KnownGap(const std::string& table, const CellComparison& x) {
  return table == "table14" && x.column->key == "zdot_ss" && x.ratio == 0.0;
}

class PublishedSteadyTable : public testing::TestWithParam<std::string> {};

TEST_P(PublishedSteadyTable, EveryAsPrintedCellWithin3PercentAndPlacedAgainstItsRoundingInterval) {
  const Solved& t = Table(GetParam());
  for (const Row& r : t.res.rows) EXPECT_TRUE(r.ok()) << r.message;
  ASSERT_TRUE(t.rounding.ok) << t.rounding.status;
  EXPECT_EQ(t.rounding.coefficients, 15);
  EXPECT_TRUE(t.cmp.eta_crit.as_printed.within);
  EXPECT_EQ(t.cmp.compared, 31);  // eta_crit + 5 rows x 6 quantities
  EXPECT_EQ(t.cmp.exceeding, GetParam() == "table14" ? 1 : 0);
  EXPECT_EQ(t.cmp.rounding.inside + t.cmp.rounding.outside, 31);
  for (const CellComparison& x : t.cmp.cells) {
    if (!x.published.present) continue;
    if (KnownGap(GetParam(), x)) {
      EXPECT_GT(x.cp.deviation_percent, 3.0);
      EXPECT_LT(x.cp.deviation_percent, 3.1);
      continue;
    }
    EXPECT_LE(x.cp.deviation_percent, 3.0) << x.column->key << " at " << x.ratio;
    EXPECT_TRUE(x.cp.within) << x.column->key << " at " << x.ratio;
    if (std::isfinite(x.span.low)) {
      EXPECT_LE(x.span.low, x.vp);
      EXPECT_GE(x.span.high, x.vp);
    }
  }
  // Golden text: the dominant coefficient's precision is computed from its printed text.
  EXPECT_NE(SteadyMarkdown(t.cmp, t.rounding, 3.0, t.rq.law, -1)
                .find("moves a cell most: A(q,w) (in 21 of them); A(q,w) is printed as 0.0006, one "
                      "significant digit, so its rounding alone is +-8 %."),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Published, PublishedSteadyTable, testing::Values("table13", "table14"));

TEST(PublishedSteadyTable, Table14ZdotAtEtaZeroAgreesWithinTheRounding) {
  const CellComparison& x = CellAt(Table("table14").cmp, 0.0, "zdot_ss");
  EXPECT_FALSE(x.cp.within);  // still outside the 3 % tolerance
  EXPECT_GT(x.cp.deviation_percent, 3.0);
  EXPECT_LT(x.cp.deviation_percent, 3.1);
  EXPECT_TRUE(x.inside);
  EXPECT_LT(x.span.low, x.published.value);
  EXPECT_NE(CellFlag(x).find("the published value is inside the rounding interval"), std::string::npos);
}

TEST(PublishedSteadyTable, Table14HalfCriticalRowPartsAsTheOtherSaturatedBranch) {
  const Solved& t = Table("table14");
  const CellComparison& theta = CellAt(t.cmp, 0.5, "theta_ss_deg");
  EXPECT_TRUE(theta.parts);
  EXPECT_EQ(theta.cause, PartsCause::kOtherSaturatedBranch);
  // and the consistent branch drifts more slowly than the printed one (docs/decoding.md, errata)
  const CellComparison& zdot = CellAt(t.cmp, 0.5, "zdot_ss");
  ASSERT_GT(zdot.published.value, 0.0);
  EXPECT_LT(zdot.vc, zdot.published.value);
}

TEST(PublishedSteadyTable, Table14DeltaPartsBecauseEq177DropsCosTheta) {
  const CellComparison& delta = CellAt(Table("table14").cmp, 2.0, "delta_ss");
  EXPECT_TRUE(delta.parts);
  EXPECT_EQ(delta.cause, PartsCause::kCosThetaOnForce);
  EXPECT_NE(CellFlag(delta).find("Eq. 177 drops the cos(theta)"), std::string::npos);
}

}  // namespace
}  // namespace smc::steady
