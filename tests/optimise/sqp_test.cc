// SLSQP with forward-difference gradients (optimiser.h, "Second algorithm").
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pipeline/optimise/optimiser.h"
#include "tests/optimise/free_variable.h"

namespace smc::opt {
namespace {

using Vec = std::vector<double>;

using test_support::Free;

Options Sqp() {
  Options o;
  o.algorithm = Algorithm::kSlsqp;
  o.fd_step_scaled = 1e-6;
  o.xtol_rel_scaled = 1e-8;
  o.ftol_rel = 0.0;
  return o;
}

TEST(Sqp, ReachesTheMinimumOfAQuadraticWithFewEvaluations) {
  const Objective f = [](const Vec& x) {
    return Evaluation{true, (x[0] - 3.0) * (x[0] - 3.0) + 10.0 * (x[1] + 1.0) * (x[1] + 1.0), ""};
  };
  const Result r = Minimise({Free("a", 0.0), Free("b", 0.0)}, f, {}, Sqp());
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], 3.0, 1e-4);
  EXPECT_NEAR(r.x[1], -1.0, 1e-4);
  // Quasi-Newton on a quadratic: a handful of gradients (3 evaluations each), far fewer than COBYLA.
  EXPECT_LT(r.evaluations, 60);
}

TEST(Sqp, ActiveConstraintIsMetAtTheOptimum) {
  // min x^2 + y^2 subject to x + y >= 1: the optimum (0.5, 0.5) on the constraint.
  const Objective f = [](const Vec& x) { return Evaluation{true, x[0] * x[0] + x[1] * x[1], ""}; };
  const Constraint c = [](const Vec& x) { return 1.0 - x[0] - x[1]; };
  const Result r = Minimise({Free("x", 2.0), Free("y", 0.0)}, f, {c}, Sqp());
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], 0.5, 1e-4);
  EXPECT_NEAR(r.x[1], 0.5, 1e-4);
  EXPECT_NEAR(r.value, 0.5, 1e-6);
}

TEST(Sqp, MaxEvaluationsCountsTheDifferencesAndIsNeverPassed) {
  const Objective rosenbrock = [](const Vec& x) {
    return Evaluation{true, 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2), ""};
  };
  Options o = Sqp();
  o.max_evaluations = 20;
  const Result r = Minimise({Free("x", -1.2), Free("y", 1.0)}, rosenbrock, {}, o);
  EXPECT_LE(r.evaluations, 20);
  EXPECT_GE(r.evaluations, 18);  // stops only when the next gradient would not fit
  EXPECT_EQ(r.nlopt_status, "NLOPT_MAXEVAL_REACHED");
  EXPECT_EQ(r.status, OptimiserStatus::kMaxEvaluations);
  EXPECT_FALSE(r.ok());
}

TEST(Sqp, RespectsBoundsWithBackwardDifferencesAtTheUpperBound) {
  Variable v{"x", 0.0, 1.0, -2.0, 1.0};
  const Objective f = [](const Vec& x) {
    EXPECT_LE(x[0], 1.0);
    return Evaluation{true, (x[0] - 5.0) * (x[0] - 5.0), ""};
  };
  const Result r = Minimise({v}, f, {}, Sqp());
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
}

TEST(Sqp, DeterministicAndNamed) {
  const Objective f = [](const Vec& x) { return Evaluation{true, std::cosh(x[0] - 0.3) + x[1] * x[1], ""}; };
  const Result a = Minimise({Free("a", 1.0), Free("b", 1.0)}, f, {}, Sqp());
  const Result b = Minimise({Free("a", 1.0), Free("b", 1.0)}, f, {}, Sqp());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_STREQ(ToString(Algorithm::kSlsqp), "sqp");
  EXPECT_STREQ(ToString(Algorithm::kCobyla), "cobyla");
  Options bad = Sqp();
  bad.fd_step_scaled = 0.0;
  EXPECT_NE(bad.Validate().find("fd_step_scaled"), std::string::npos);
}

}  // namespace
}  // namespace smc::opt
