#include "pipeline/diff/tolerance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace smc::diff {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

TEST(Tolerance, EachClassAllowsWhatItSays) {
  const Tolerance& closed = ToleranceNamed("closed_form");
  const Tolerance& optimiser = ToleranceNamed("optimiser_path");
  EXPECT_TRUE(Within(1.0, 1.0 + 1e-12, closed));
  EXPECT_FALSE(Within(1.0, 1.0 + 1e-8, closed));
  EXPECT_TRUE(Within(1.098, 1.098 * (1 + 5e-4), optimiser));
  EXPECT_FALSE(Within(1.098, 1.098 * (1 + 5e-3), optimiser));
  // The absolute part decides near zero.
  EXPECT_TRUE(Within(0.0, 5e-7, optimiser));
  EXPECT_FALSE(Within(0.0, 5e-6, optimiser));
}

TEST(Tolerance, NonFiniteNumbersAgreeOnlyWithThemselves) {
  const Tolerance& t = ToleranceNamed("optimiser_path");
  EXPECT_TRUE(Within(kInf, kInf, t));
  EXPECT_FALSE(Within(kInf, -kInf, t));
  EXPECT_FALSE(Within(1e308, kInf, t));
  EXPECT_TRUE(Within(std::nan(""), std::nan(""), t));
  EXPECT_FALSE(Within(0.0, std::nan(""), t));
}

TEST(Tolerance, PrintedNumbersMayDifferByOneUnitOfTheirLastDigit) {
  const Tolerance& t = ToleranceNamed("closed_form");
  EXPECT_TRUE(Within(0.1234, 0.1235, t, 1e-4));
  EXPECT_FALSE(Within(0.1234, 0.1236, t, 1e-4));
  EXPECT_FALSE(Within(0.1234, 0.1235, t, 0.0));
}

TEST(Tolerance, ClassFollowsTheScenarioKindAndTheKey) {
  EXPECT_EQ(ToleranceFor("control_laws", "K").name, "closed_form");
  EXPECT_EQ(ToleranceFor("gain_audit", "eigenvalues").name, "closed_form");
  EXPECT_EQ(ToleranceFor("steady_state", "as_printed").name, "converged_solver");
  EXPECT_EQ(ToleranceFor("simulation", "z").name, "integration");
  EXPECT_EQ(ToleranceFor("simulation", "steps").name, "step_counts");
  EXPECT_EQ(ToleranceFor("simulation", "rhs_evaluations").name, "step_counts");
  EXPECT_EQ(ToleranceFor("ensemble", "rms_error_ft").name, "integration");
  EXPECT_EQ(ToleranceFor("optimisation", "rms_error_ft").name, "optimiser_path");
  EXPECT_EQ(ToleranceFor("optimisation", "steps").name, "optimiser_path");
  EXPECT_EQ(ToleranceFor("approach", "mean_depth_ft").name, "optimiser_path");
  EXPECT_EQ(ToleranceFor("comparison_summary", "factor").name, "optimiser_path");
  EXPECT_EQ(ToleranceFor("index", "").name, "optimiser_path");
  EXPECT_EQ(ToleranceFor("a_kind_nobody_classified", "x").name, "closed_form");
  EXPECT_EQ(ToleranceFor("optimisation", "published_rms_error_ft").name, "closed_form");
  EXPECT_EQ(ToleranceFor("comparison_summary", "published").name, "closed_form");
  EXPECT_EQ(ToleranceFor("steady_state", "Published").name, "closed_form");  // a CSV column
}

TEST(Tolerance, ClassesGoFromStrictToLoose) {
  const auto& classes = ToleranceClasses();
  ASSERT_GE(classes.size(), 2u);
  EXPECT_EQ(classes.front().name, "closed_form");
  for (const auto& c : classes) EXPECT_FALSE(c.meaning.empty()) << c.name;
}

}  // namespace
}  // namespace smc::diff
