// Rounding intervals of the steady-state cells (pipeline/steady_state/rounding.h).
#include "pipeline/steady_state/rounding.h"

#include <gtest/gtest.h>

#include <cmath>

#include "models/model_loader.h"
#include "pipeline/design/law_builder.h"

namespace smc::steady {
namespace {

const std::string kRoot = SMC_SOURCE_ROOT;

Request Table14Request() {
  const SuboffModel m = LoadModel(kRoot + "/models/suboff_6kt.yaml");
  design::LawRequest rq;
  rq.planes = {kStern};
  rq.spec.source = design::LawSource::kPrinted;
  rq.spec.S_T = Eigen::RowVectorXd::Map(std::vector<double>{1.0, -67.5592, -15.4082, 0.0830}.data(), 4);
  rq.spec.K = Eigen::RowVectorXd::Map(std::vector<double>{-0.2803, 84.8578, 7.06, 0.0}.data(), 4);
  rq.phi = {1.0};
  rq.eta = {1.0};
  const design::BuiltLaw b = design::BuildLaw(m, rq);
  EXPECT_TRUE(b.ok) << b.message;
  return Request{m, b.law, 0.05, 0.0, {0.0, 1.1}, -1};
}

std::vector<PrintedCoefficient> Table14Coefficients() {
  return RoundedCoefficients(ReadPrintedText(kRoot + "/models/suboff_6kt.yaml",
                                             kRoot + "/scenarios/table14.yaml"),
                             kStern);
}

TEST(Rounding, MovesEveryNonzeroPrintedCoefficientByHalfItsLastDigit) {
  const auto coeffs = Table14Coefficients();
  // A rows w', q' (6) + u + B stern column (2) + S theta.. z (3) + K w, q, theta (K_z = 0 exact).
  ASSERT_EQ(coeffs.size(), 15u);
  auto half = [&](const std::string& name) {
    for (const auto& c : coeffs)
      if (c.name == name) return c.half_unit;
    ADD_FAILURE() << "no coefficient " << name;
    return 0.0;
  };
  EXPECT_DOUBLE_EQ(half("A(q,q)"), 5e-5);   // -0.0680: the trailing zero is a printed digit
  EXPECT_DOUBLE_EQ(half("B(q)"), 5e-6);     // -0.00272
  EXPECT_DOUBLE_EQ(half("K(theta)"), 5e-3);  // 7.06
  EXPECT_DOUBLE_EQ(half("S(z)"), 5e-5);     // 0.0830
  EXPECT_DOUBLE_EQ(half("u"), 5e-5);        // 10.1269
}

// Significant digits and the relative half unit come from the printed text.
TEST(Rounding, PrecisionCountsSignificantDigitsOfThePrintedText) {
  const CoefficientPrecision aqw = PrecisionOf("A(q,w)", "0.0006");
  EXPECT_EQ(aqw.significant_digits, 1);
  EXPECT_NEAR(aqw.half_unit_percent, 100.0 * 5e-5 / 6e-4, 1e-9);  // 8.3 %
  EXPECT_EQ(PrecisionOf("A(q,q)", "-0.0680").significant_digits, 3);  // trailing zero counts
  EXPECT_EQ(PrecisionOf("u", "10.1269").significant_digits, 6);
  EXPECT_EQ(PrecisionOf("x", "8.6e5").significant_digits, 2);
  EXPECT_EQ(PrecisionOf("zero", "0.0").significant_digits, 0);  // exact: not a rounded number
  EXPECT_EQ(PrecisionOf("none", "").significant_digits, 0);
}

// The result carries the precision of every moved coefficient, looked up by name.
TEST(Rounding, ResultCarriesThePrecisionOfEachMovedCoefficient) {
  const RoundingResult r =
      RoundingIntervals(Table14Request(), Mode::kAsPrinted, Table14Coefficients());
  ASSERT_TRUE(r.ok) << r.status;
  EXPECT_EQ(r.precision.size(), 15u);
  const CoefficientPrecision* aqw = r.PrecisionOf("A(q,w)");
  ASSERT_NE(aqw, nullptr);
  EXPECT_EQ(aqw->printed, "0.0006");
  EXPECT_EQ(aqw->significant_digits, 1);
  EXPECT_EQ(r.PrecisionOf("A(z,z)"), nullptr);  // a structural zero is not moved
}

TEST(Rounding, TallyCountsInsideOutsideAndTheMostDominantCoefficient) {
  RoundingTally t;
  EXPECT_EQ(t.MostDominant(), "");
  t.Add(true, "B(q)");
  t.Add(false, "A(q,w)");
  EXPECT_EQ(t.MostDominant(), "A(q,w)");  // a tie: the first by name
  t.Add(true, "B(q)");
  t.Add(true, "");
  EXPECT_EQ(t.inside, 3);
  EXPECT_EQ(t.outside, 1);
  EXPECT_EQ(t.MostDominant(), "B(q)");
  EXPECT_EQ(t.cells_moved_most.at("B(q)"), 2);
}

TEST(Rounding, ShiftsKeepKsTheInverseOfSTransposeB) {
  const Request base = Table14Request();
  for (const auto& c : Table14Coefficients()) {
    Request r = base;
    c.shift(r, 1e-3);
    const double SB = (r.law.S.col(0).transpose() * r.model.B.col(kStern))(0, 0);
    EXPECT_NEAR(r.law.Ks(0, 0), -1.0 / SB, 1e-12) << c.name;
  }
}

TEST(Rounding, NoCoefficientsGiveTheValueItself) {
  const Request base = Table14Request();
  const RoundingResult r = RoundingIntervals(base, Mode::kAsPrinted, {});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.eta_crit.low, r.eta_crit.high);
  const double zdot0 = SolveSteadyState(base, Mode::kAsPrinted, 0.0).zdot_ft_s;
  EXPECT_EQ(r.rows[0][int(Cell::kZdot)].low, zdot0);
  EXPECT_EQ(r.rows[0][int(Cell::kZdot)].high, zdot0);
}

// Every corner of the rounding box (each printed coefficient at +- half a unit) lies inside
// the interval: the first-order span widened to the corners its signs point to. Table 14,
// eta = 0, z': the cancellation of docs/steady_states.md.
TEST(Rounding, EveryCornerOfTheRoundingBoxLiesInsideTheInterval) {
  const Request base = Table14Request();
  const auto coeffs = Table14Coefficients();
  const RoundingResult r = RoundingIntervals(base, Mode::kAsPrinted, coeffs);
  ASSERT_TRUE(r.ok) << r.status;
  const Interval zi = r.rows[0][int(Cell::kZdot)];
  const double zdot0 = SolveSteadyState(base, Mode::kAsPrinted, 0.0).zdot_ft_s;
  ASSERT_LT(zi.low, zdot0);
  ASSERT_GT(zi.high, zdot0);
  // Sum of the first-order changes: the interval is at least that wide on each side.
  double half = 0.0;
  for (const auto& c : coeffs) {
    Request up = base, dn = base;
    c.shift(up, c.half_unit);
    c.shift(dn, -c.half_unit);
    half += 0.5 * std::abs(SolveSteadyState(up, Mode::kAsPrinted, 0.0).zdot_ft_s -
                           SolveSteadyState(dn, Mode::kAsPrinted, 0.0).zdot_ft_s);
  }
  EXPECT_LE(zi.low, zdot0 - half + 1e-12);
  EXPECT_GE(zi.high, zdot0 + half - 1e-12);
  const double width = zi.high - zi.low;
  unsigned pattern = 0x2b5u;
  double lowest = zdot0, highest = zdot0;
  for (int k = 0; k < 64; ++k) {
    Request corner = base;
    pattern = pattern * 1103515245u + 12345u;
    for (std::size_t i = 0; i < coeffs.size(); ++i)
      coeffs[i].shift(corner, ((pattern >> (i % 16 + 8)) & 1u) ? coeffs[i].half_unit : -coeffs[i].half_unit);
    const double z = SolveSteadyState(corner, Mode::kAsPrinted, 0.0).zdot_ft_s;
    lowest = std::min(lowest, z);
    highest = std::max(highest, z);
    EXPECT_GE(z, zi.low - 1e-9 * width) << "corner " << k;
    EXPECT_LE(z, zi.high + 1e-9 * width) << "corner " << k;
  }
  // and the random corners fill a good part of it (the interval is not padded).
  EXPECT_GT(highest - lowest, 0.5 * width);
}

// The moved solves run on several threads; the intervals are the same bits as on one.
TEST(Rounding, IntervalsDoNotDependOnTheThreadCount) {
  const Request base = Table14Request();
  const auto coeffs = Table14Coefficients();
  const RoundingResult one = RoundingIntervals(base, Mode::kAsPrinted, coeffs, 1);
  ASSERT_TRUE(one.ok) << one.status;
  for (int threads : {2, 3, 8}) {
    const RoundingResult many = RoundingIntervals(base, Mode::kAsPrinted, coeffs, threads);
    ASSERT_TRUE(many.ok) << many.status;
    EXPECT_EQ(many.eta_crit.low, one.eta_crit.low) << threads;
    EXPECT_EQ(many.eta_crit.high, one.eta_crit.high) << threads;
    EXPECT_EQ(many.eta_crit.dominant, one.eta_crit.dominant) << threads;
    ASSERT_EQ(many.rows.size(), one.rows.size());
    for (std::size_t r = 0; r < one.rows.size(); ++r)
      for (int k = 0; k < kCells; ++k) {
        EXPECT_EQ(many.rows[r][k].low, one.rows[r][k].low) << threads << " " << r << " " << k;
        EXPECT_EQ(many.rows[r][k].high, one.rows[r][k].high) << threads << " " << r << " " << k;
        EXPECT_EQ(many.rows[r][k].dominant, one.rows[r][k].dominant);
      }
  }
}

TEST(Rounding, InsideRoundingWidensByThePublishedHalfUnitAndMatchesInfinities) {
  EXPECT_TRUE(InsideRounding(1.0, 0.0, {0.9, 1.1, ""}));
  EXPECT_FALSE(InsideRounding(1.0, 0.0, {1.1, 1.3, ""}));
  EXPECT_TRUE(InsideRounding(1.0, 0.1, {1.1, 1.3, ""}));
  EXPECT_TRUE(InsideRounding(INFINITY, 0.0, {INFINITY, INFINITY, ""}));
  EXPECT_FALSE(InsideRounding(INFINITY, 0.0, {-INFINITY, -INFINITY, ""}));
  EXPECT_FALSE(InsideRounding(1.0, 0.0, {INFINITY, INFINITY, ""}));
}

}  // namespace
}  // namespace smc::steady
