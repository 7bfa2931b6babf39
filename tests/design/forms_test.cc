// The designs against the printed numbers (law_comparison.h, case_audit.h): every verdict is a
// field, and laws_report.h words it.
#include <gtest/gtest.h>

#include "pipeline/design/case_audit.h"
#include "pipeline/design/law_builder.h"
#include "pipeline/design/law_comparison.h"
#include "pipeline/design/laws_report.h"
#include "tests/support/model_fixture.h"

namespace smc::design {
namespace {

// A printed number as the reference reads it (its decimals give its half unit).
compare::Printed Print(const std::string& text) { return compare::Reference::Parse(YAML::Load(text)); }

const compare::Reference& Thesis() {
  static const compare::Reference ref(std::string(SMC_SOURCE_ROOT) + "/reference/thesis_tables.yaml");
  return ref;
}

// A one-surface design S = [1, 0.5], K = [0.1, -2.0] against printed values.
SurfaceDesign OneSurface() {
  SurfaceDesign sd;
  sd.ok = true;
  sd.S = Eigen::MatrixXd(2, 1);
  sd.S << 1.0, 0.5;
  sd.K = Eigen::MatrixXd(1, 2);
  sd.K << 0.1, -2.0;
  return sd;
}

TEST(LawComparison, EachEntryHasItsVerdictAndTheLawItsTolerance) {
  PrintedLaw printed;
  printed.S_T = {{Print("1"), Print("0.505")}};  // the 1 is structural; 1 % off
  printed.K = {{Print("0.1"), Print("-2.2")}};     // 0.1 agrees; -2.2 is 9 % off
  LawComparison lc = CompareLaw(OneSurface(), printed, false, 2.0);
  ASSERT_EQ(lc.entries.size(), 3u);  // the structural 1 is not an entry
  EXPECT_EQ(lc.entries[0].comparison.verdict, compare::CoefficientVerdict::kAgrees);
  EXPECT_EQ(lc.entries[2].entry, "K[0][q]");
  EXPECT_EQ(lc.entries[2].comparison.verdict, compare::CoefficientVerdict::kExceeds);
  EXPECT_EQ(lc.compared, 3);
  EXPECT_EQ(lc.exceeding, 1);
  EXPECT_FALSE(lc.within_tolerance);
  EXPECT_EQ(LawsSummaryRow("d", "Eq. 1", {1.0}, lc).back(), "EXCEEDS");
  lc = CompareLaw(OneSurface(), printed, false, 10.0);
  EXPECT_TRUE(lc.within_tolerance);
  EXPECT_EQ(lc.exceeding, 0);
  EXPECT_EQ(LawsSummaryRow("d", "Eq. 1", {1.0}, lc).back(), "ok");
}

// Table 16's optimised ss4_beam surface is a proven misprint; Table 17's optimised ss3_head
// agrees only through the printed Ks of Eq. 217; Table 15's initial ss3_head agrees.
CaseAudit AuditOf(const std::string& table, const std::string& stage, const std::string& kase) {
  const compare::Reference& ref = Thesis();
  const bool integral = table == "table17";
  const std::string base = table + "." + stage;
  Eigen::MatrixXd Ks(2, 2);
  const auto ks = ref.Matrix("control_laws.mimo_basic.Ks");
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) Ks(r, c) = ks[r][c].value;
  const auto& m = test_support::Model6kt();
  return AuditCase(DesignA(m, integral), DesignB(m, {kBow, kStern}, integral), Ks,
                   ref.Matrix(base + ".S_lower." + kase), ref.Matrix(base + ".K_T." + kase),
                   ref.Eigenvalues(base + ".eigenvalues." + kase), 0.5, 0.001);
}

TEST(CaseAudit, TheCaseFlagIsComputedFromItsFindings) {
  const CaseAudit misprint = AuditOf("table16", "optimized", "ss4_beam");
  ASSERT_TRUE(misprint.audit.ok) << misprint.audit.message;
  EXPECT_EQ(misprint.Flag(), CaseFlag::kMisprint);
  EXPECT_GT(misprint.Problems(), 0);
  const CaseAudit via_Ks = AuditOf("table17", "optimized", "ss3_head");
  EXPECT_EQ(via_Ks.Flag(), CaseFlag::kOkWithPrintedKs);
  EXPECT_FALSE(via_Ks.through_printed_Ks.empty());
  EXPECT_EQ(via_Ks.Problems(), 0);
  const CaseAudit ok = AuditOf("table15", "initial", "ss3_head");
  EXPECT_EQ(ok.Flag(), CaseFlag::kOk);
  EXPECT_EQ(ok.cells_exceeding, 0);
  EXPECT_GT(ok.cells_compared, 8);
}

}  // namespace
}  // namespace smc::design
