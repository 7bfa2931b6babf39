// The cell comparison that decides every verdict of the reports (pipeline/compare/cells.h),
// against hand-computed deviations, and the printed precision it reads (reference.h).
#include "pipeline/compare/cells.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

namespace smc::compare {
namespace {

Printed Cell(const std::string& yaml_scalar) { return Reference::Parse(YAML::Load(yaml_scalar)); }

TEST(Printed, KeepsThePrintedPrecision) {
  const Printed p = Cell("0.0170");
  EXPECT_TRUE(p.present);
  EXPECT_FALSE(p.infinite);
  EXPECT_DOUBLE_EQ(p.value, 0.017);
  EXPECT_EQ(p.decimals, 4);
  EXPECT_DOUBLE_EQ(p.HalfUnit(), 0.00005);
  EXPECT_EQ(Cell("12").decimals, 0);
  EXPECT_DOUBLE_EQ(Cell("12").HalfUnit(), 0.5);
  EXPECT_FALSE(Cell("~").present);  // null: unreadable in the OCR
  EXPECT_TRUE(Cell(".inf").infinite);
}

TEST(CompareCell, DeviationIsPercentOfThePublishedMagnitude) {
  const CellComparison c = CompareCell(Cell("-2.00"), -2.05, 3.0);
  EXPECT_TRUE(c.has_published);
  EXPECT_NEAR(c.deviation_percent, 2.5, 1e-12);  // 100 * 0.05 / 2
  EXPECT_TRUE(c.within);
  EXPECT_EQ(c.Verdict(), "ok");
  const CellComparison far = CompareCell(Cell("-2.00"), -2.05, 2.0);
  EXPECT_FALSE(far.within);
  EXPECT_EQ(far.Verdict(), "EXCEEDS");
}

TEST(CompareCell, TheToleranceIsInclusive) {
  // 100 * |1.5 - 1| / 1 = 50 exactly in binary.
  EXPECT_TRUE(CompareCell(Cell("1.0"), 1.5, 50.0).within);
  EXPECT_FALSE(CompareCell(Cell("1.0"), 1.5, 49.999).within);
}

TEST(CompareCell, AMissingCellHasNoVerdict) {
  const CellComparison c = CompareCell(Cell("~"), 1.0, 5.0);
  EXPECT_FALSE(c.has_published);
  EXPECT_FALSE(c.within);
  EXPECT_EQ(c.Verdict(), "n/a");
}

TEST(CompareCell, APrintedZeroIsMetWithinHalfItsLastDigit) {
  const Printed zero = Cell("0.000");
  EXPECT_TRUE(CompareCell(zero, 0.0004, 1.0).within);   // rounds to 0.000
  EXPECT_TRUE(CompareCell(zero, -0.00049, 1.0).within);  // either sign
  EXPECT_FALSE(CompareCell(zero, 0.0006, 1.0).within);
  EXPECT_TRUE(std::isinf(CompareCell(zero, 0.0004, 1.0).deviation_percent));
  EXPECT_EQ(CompareCell(zero, 0.0, 1.0).deviation_percent, 0.0);
}

TEST(CompareCell, InfinityAgreesOnlyWithInfinityOfEitherSign) {
  const Printed inf = Cell(".inf");
  EXPECT_TRUE(CompareCell(inf, INFINITY, 1.0).within);
  EXPECT_TRUE(CompareCell(inf, -INFINITY, 1.0).within);  // the thesis prints no sign
  EXPECT_EQ(CompareCell(inf, -INFINITY, 1.0).deviation_percent, 0.0);
  EXPECT_FALSE(CompareCell(inf, 1e300, 1.0).within);
  EXPECT_FALSE(CompareCell(Cell("12.5"), INFINITY, 1e9).within);
  EXPECT_TRUE(std::isinf(CompareCell(Cell("12.5"), INFINITY, 1.0).deviation_percent));
}

TEST(CompareCell, AFailedReproductionNeverAgrees) {
  const CellComparison c = CompareCell(Cell("1.25"), NAN, 100.0);
  EXPECT_TRUE(c.has_published);
  EXPECT_FALSE(c.within);
  EXPECT_EQ(c.Verdict(), "EXCEEDS");
}

TEST(FormatNumber, FixedDecimalsInfinitiesAndFailures) {
  EXPECT_EQ(FormatNumber(0.01749, 4), "0.0175");
  EXPECT_EQ(FormatNumber(-2.0, 2), "-2.00");
  EXPECT_EQ(FormatNumber(INFINITY, 2), "inf");
  EXPECT_EQ(FormatNumber(-INFINITY, 2), "-inf");
  EXPECT_EQ(FormatNumber(NAN, 2), "failed");
  EXPECT_EQ(FormatNumber(1e20, 2), "1e+20");  // %.6g beyond 1e15, never 20 digits
  EXPECT_EQ(FormatPercent(2.345), "2.35");
  EXPECT_EQ(FormatPercent(NAN), "failed");  // never "nan" in a cell (docs/conventions.md, numbers as text)
}

TEST(FormatNumber, NaNTakesTheCallersTextAndNothingElseDoes) {
  EXPECT_EQ(FormatNumber(NAN, 3, "n/a"), "n/a");  // an ensemble statistic of no members
  EXPECT_EQ(FormatNumber(0.01749, 4, "n/a"), "0.0175");
  EXPECT_EQ(FormatNumber(-INFINITY, 1, "n/a"), "-inf");
  EXPECT_EQ(FormatNumber(1e20, 2, "n/a"), "1e+20");
  EXPECT_EQ(FormatPercent(INFINITY), "inf");
}

// The control laws' agreement rule (CompareCoefficient): within the tolerance, or reproducing
// the printed digit; structural entries are not counted.
TEST(CompareCoefficient, ThePrintedDigitAgreesAndStructuralEntriesAreNotCounted) {
  const CoefficientComparison within = CompareCoefficient(Cell("-0.0985"), -0.0990, 1.0, false);
  EXPECT_EQ(within.verdict, CoefficientVerdict::kAgrees);
  EXPECT_TRUE(within.counted());
  // 0.0006 printed, 0.00064 reproduced: 6.7 % off, but the printed digit is reproduced.
  const CoefficientComparison digit = CompareCoefficient(Cell("0.0006"), 0.00064, 2.0, false);
  EXPECT_TRUE(digit.rounds_to_print);
  EXPECT_TRUE(digit.cell.within);
  EXPECT_EQ(digit.verdict, CoefficientVerdict::kRoundsToPrinted);
  EXPECT_EQ(CoefficientFlag(digit.verdict), "ok (rounds to the printed digit)");
  const CoefficientComparison off = CompareCoefficient(Cell("0.0006"), 0.00070, 2.0, false);
  EXPECT_EQ(off.verdict, CoefficientVerdict::kExceeds);
  EXPECT_FALSE(off.cell.within);
  EXPECT_EQ(CoefficientFlag(off.verdict), "EXCEEDS");
  // An exact zero (or the normalised 1 of S) is structural: silent when it matches.
  const CoefficientComparison zero = CompareCoefficient(Cell("0"), 0.0, 2.0, false);
  EXPECT_FALSE(zero.counted());
  EXPECT_EQ(zero.verdict, CoefficientVerdict::kStructural);
  EXPECT_EQ(CoefficientFlag(zero.verdict), "");
  EXPECT_EQ(CompareCoefficient(Cell("0"), 0.7, 2.0, false).verdict, CoefficientVerdict::kStructuralDiffers);
  EXPECT_EQ(CompareCoefficient(Cell("1"), 1.0, 2.0, true).verdict, CoefficientVerdict::kStructural);
  EXPECT_FALSE(CompareCoefficient(Cell("1"), 1.0, 2.0, true).counted());
}

}  // namespace
}  // namespace smc::compare
