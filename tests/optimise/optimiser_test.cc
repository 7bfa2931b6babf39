#include "pipeline/optimise/optimiser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/optimise/free_variable.h"
#include "tests/support/thrown_message.h"

namespace smc::opt {
namespace {

using Vec = std::vector<double>;

using test_support::Free;

Objective Smooth(double (*f)(const Vec&)) {
  return [f](const Vec& x) { return Evaluation{true, f(x), ""}; };
}

double ShiftedQuadratic(const Vec& x) {
  return (x[0] - 3.0) * (x[0] - 3.0) + 10.0 * (x[1] + 1.0) * (x[1] + 1.0);
}
double SumOfSquares(const Vec& x) { return x[0] * x[0] + x[1] * x[1]; }
double Rosenbrock(const Vec& x) {
  return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
}
// x + y >= 1 written as c(x) <= 0.
double HalfPlane(const Vec& x) { return 1.0 - x[0] - x[1]; }

TEST(Minimise, SmoothQuadraticReachesKnownMinimum) {
  Options o;
  o.xtol_rel_scaled = 1e-7;
  o.ftol_rel = 0.0;
  const Result r = Minimise({Free("a", 0.0), Free("b", 0.0)}, Smooth(ShiftedQuadratic), {}, o);
  EXPECT_EQ(r.nlopt_status, "NLOPT_XTOL_REACHED") << r.BriefReport();
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.status, OptimiserStatus::kConverged);
  EXPECT_STREQ(ToString(r.status), "converged");
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], 3.0, 1e-5);
  EXPECT_NEAR(r.x[1], -1.0, 1e-5);
  EXPECT_LT(r.value, 1e-9);
  EXPECT_EQ(r.initial_value, ShiftedQuadratic({0.0, 0.0}));
  EXPECT_TRUE(r.initial_ok);
  EXPECT_EQ(r.failed_evaluations, 0);
  EXPECT_EQ(static_cast<int>(r.history.size()), r.evaluations);
  EXPECT_EQ(r.history.front().x, (Vec{0.0, 0.0}));
}

TEST(Minimise, ConstrainedOptimumOnTheConstraint) {
  Options o;
  o.xtol_rel_scaled = 1e-7;
  o.ftol_rel = 0.0;  // stop on x alone, so x is accurate to about xtol
  const Result r = Minimise({Free("x", 2.0), Free("y", 0.0)}, Smooth(SumOfSquares), {HalfPlane}, o);
  EXPECT_EQ(r.nlopt_status, "NLOPT_XTOL_REACHED") << r.BriefReport();
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], 0.5, 1e-5);
  EXPECT_NEAR(r.x[1], 0.5, 1e-5);
  EXPECT_NEAR(r.value, 0.5, 1e-5);
  ASSERT_EQ(r.constraints.size(), 1u);
  EXPECT_LE(r.constraints[0], 0.0);
  EXPECT_NEAR(r.constraints[0], 0.0, 1e-5);
  ASSERT_TRUE(r.best_feasible.has_value());
  EXPECT_LE(r.value, r.best_feasible->value);
}

TEST(Minimise, BoundsAreRespectedAndActive) {
  // Minimum of (x - 3)^2 + 10 (y + 1)^2 with x <= 2, y >= 0: (2, 0).
  Options o;
  o.xtol_rel_scaled = 1e-7;
  std::vector<Variable> v = {Free("a", 0.0), Free("b", 1.0)};
  v[0].upper = 2.0;
  v[1].lower = 0.0;
  const Result r = Minimise(v, Smooth(ShiftedQuadratic), {}, o);
  EXPECT_TRUE(r.ok()) << r.BriefReport();
  EXPECT_NEAR(r.x[0], 2.0, 1e-6);
  EXPECT_NEAR(r.x[1], 0.0, 1e-6);
  for (const EvaluationRecord& e : r.history) {
    EXPECT_LE(e.x[0], 2.0);
    EXPECT_GE(e.x[1], 0.0);
  }
}

// Variables of magnitude 1e4 and 1e-3: f is O(1) in their typical changes.
double BadlyScaled(const Vec& x) {
  const double a = (x[0] - 2.5e4) / 1e4, b = (x[1] - 3e-3) / 1e-3;
  return a * a + b * b + 0.5 * a * b;
}

TEST(Minimise, ScalesMakeBadlyScaledVariablesConverge) {
  Options o;
  o.xtol_rel_scaled = 1e-6;
  const Result scaled =
      Minimise({Free("big", 1e4, 1e4), Free("small", 1e-3, 1e-3)}, Smooth(BadlyScaled), {}, o);
  EXPECT_TRUE(scaled.ok()) << scaled.BriefReport();
  EXPECT_NEAR(scaled.x[0], 2.5e4, 1e4 * 1e-4);
  EXPECT_NEAR(scaled.x[1], 3e-3, 1e-3 * 1e-4);
  EXPECT_LT(scaled.value, 1e-8);

  // The same problem with unit scales: a trust radius of 1 is nothing for the first
  // variable and huge for the second; COBYLA stalls far from the minimum.
  const Result unscaled =
      Minimise({Free("big", 1e4), Free("small", 1e-3)}, Smooth(BadlyScaled), {}, o);
  EXPECT_GT(unscaled.value, 1e3 * scaled.value + 1e-6) << unscaled.BriefReport();
}

TEST(Minimise, FailedEvaluationsArePenalisedCountedAndNeverChosen) {
  // The simulation "diverges" for y > 0.5; COBYLA's first simplex steps into it.
  // Minimum of (x - 2)^2 + y^2 subject to x <= 1.5: (1.5, 0).
  int calls = 0;
  const Objective objective = [&calls](const Vec& x) {
    ++calls;
    if (x[1] > 0.5) return Evaluation{false, 0.0, "depth diverged at t = 12 s"};
    return Evaluation{true, (x[0] - 2.0) * (x[0] - 2.0) + x[1] * x[1], ""};
  };
  const Constraint x_at_most_1_5 = [](const Vec& x) { return x[0] - 1.5; };
  Options o;
  o.xtol_rel_scaled = 1e-7;
  std::vector<Progress> seen;
  const Result r = Minimise({Free("x", 0.0), Free("y", 0.0)}, objective, {x_at_most_1_5}, o,
                            [&seen](const Progress& p) { seen.push_back(p); });
  EXPECT_GT(r.failed_evaluations, 0);
  EXPECT_EQ(r.first_failure_status, "depth diverged at t = 12 s");
  EXPECT_NE(r.message.find("failed (first: depth diverged at t = 12 s)"), std::string::npos)
      << r.message;
  EXPECT_EQ(r.evaluations, calls);
  int failed_in_history = 0;
  for (const EvaluationRecord& e : r.history) {
    if (e.ok) continue;
    ++failed_in_history;
    EXPECT_EQ(e.value, o.failure_penalty);
    EXPECT_FALSE(e.feasible);
    EXPECT_NE(e.x, r.x);
  }
  EXPECT_EQ(failed_in_history, r.failed_evaluations);
  // Default ftol_rel = 1e-6 stops on f: x is then good to about sqrt(ftol_rel).
  EXPECT_TRUE(r.ok()) << r.BriefReport();
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], 1.5, 1e-3);
  EXPECT_NEAR(r.x[1], 0.0, 1e-3);
  EXPECT_NEAR(r.value, 0.25, 1e-6);

  // One progress report per evaluation, then a final one.
  ASSERT_EQ(static_cast<int>(seen.size()), r.evaluations + 1);
  EXPECT_TRUE(seen.back().finished);
  EXPECT_FALSE(seen.front().finished);
  EXPECT_EQ(seen[r.evaluations - 1].evaluations, r.evaluations);
  ASSERT_TRUE(seen.back().best_feasible_value.has_value());
  EXPECT_EQ(*seen.back().best_feasible_value, r.best_feasible->value);
}

TEST(Minimise, GradedFailuresLeadOutOfARegionWhereEverythingFails) {
  // Every x < 4 "diverges", later the nearer it is to 4 (severity (4 - x) / 10); beyond, the
  // objective is (x - 5)^2. From x = -3 a flat penalty gives COBYLA no direction; the graded
  // one is a slope towards the designs that survive.
  const Objective graded = [](const Vec& x) {
    if (x[0] < 4.0) {
      Evaluation e{false, 0.0, "diverged"};
      e.failure_severity = (4.0 - x[0]) / 10.0;
      return e;
    }
    return Evaluation{true, (x[0] - 5.0) * (x[0] - 5.0), ""};
  };
  Options o;
  o.max_evaluations = 60;
  o.initial_step_scaled = 1.0;
  const Result r = Minimise({Free("x", -3.0)}, graded, {}, o);
  ASSERT_TRUE(r.feasible) << r.BriefReport();
  EXPECT_NEAR(r.x[0], 5.0, 1e-2);
  for (const EvaluationRecord& e : r.history) {
    if (e.ok) continue;
    const double severity = (4.0 - e.x[0]) / 10.0;
    EXPECT_DOUBLE_EQ(e.value, o.failure_penalty * (1.0 + std::clamp(severity, 0.0, 1.0)) / 2.0);
  }
  // The same problem with ungraded failures (severity 1) stays where it started.
  const Objective flat = [](const Vec& x) {
    if (x[0] < 4.0) return Evaluation{false, 0.0, "diverged"};
    return Evaluation{true, (x[0] - 5.0) * (x[0] - 5.0), ""};
  };
  const Result stuck = Minimise({Free("x", -3.0)}, flat, {}, o);
  EXPECT_FALSE(stuck.feasible) << stuck.BriefReport();
}

TEST(Minimise, NonFiniteObjectiveCountsAsFailure) {
  const Objective objective = [](const Vec& x) {
    return Evaluation{true, x[0] > 0.5 ? NAN : (x[0] + 1.0) * (x[0] + 1.0), ""};
  };
  const Result r = Minimise({Free("x", 0.0)}, objective, {}, Options{});
  EXPECT_GT(r.failed_evaluations, 0);
  EXPECT_NE(r.first_failure_status.find("non-finite"), std::string::npos);
  EXPECT_NEAR(r.x[0], -1.0, 1e-3);
}

TEST(Minimise, MaxEvaluationsReached) {
  Options o;
  o.max_evaluations = 25;
  const Result r = Minimise({Free("x", -1.2), Free("y", 1.0)}, Smooth(Rosenbrock), {}, o);
  EXPECT_EQ(r.nlopt_status, "NLOPT_MAXEVAL_REACHED");
  EXPECT_EQ(r.status, OptimiserStatus::kMaxEvaluations);
  EXPECT_EQ(r.nlopt_code, 5);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.evaluations, 25);
  EXPECT_EQ(r.history.size(), 25u);
  EXPECT_LT(r.value, r.initial_value);
  EXPECT_NE(r.BriefReport().find("not converged"), std::string::npos);
}

TEST(Minimise, BestFeasiblePointReplacesAnInfeasibleNloptPoint) {
  // Stopped early, COBYLA's best vertex (by its merit function) is infeasible here;
  // the best feasible point evaluated so far is the answer.
  Options o;
  o.max_evaluations = 8;
  const Result r = Minimise({Free("x", 1.0), Free("y", 1.0)}, Smooth(SumOfSquares), {HalfPlane}, o);
  EXPECT_FALSE(r.nlopt_point.feasible) << r.BriefReport();
  EXPECT_GT(r.nlopt_point.max_constraint, 0.0);
  ASSERT_TRUE(r.best_feasible.has_value());
  EXPECT_EQ(r.chosen, "best_feasible");
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.x, r.best_feasible->x);
  EXPECT_LE(r.constraints[0], 0.0);
  EXPECT_NE(r.message.find("best feasible evaluated point is reported instead"), std::string::npos)
      << r.message;
  for (const EvaluationRecord& e : r.history) {
    if (e.feasible) {
      EXPECT_GE(e.value, r.value);
    }
  }
}

TEST(Minimise, NoFeasiblePointIsReported) {
  // x + y >= 1 and x + y <= -1 cannot both hold.
  const Constraint other_side = [](const Vec& x) { return x[0] + x[1] + 1.0; };
  Options o;
  o.max_evaluations = 60;
  const Result r =
      Minimise({Free("x", 0.0), Free("y", 0.0)}, Smooth(SumOfSquares), {HalfPlane, other_side}, o);
  EXPECT_FALSE(r.feasible);
  EXPECT_FALSE(r.best_feasible.has_value());
  EXPECT_EQ(r.chosen, "nlopt");
  EXPECT_NE(r.message.find("No evaluated point satisfied every constraint"), std::string::npos);
  EXPECT_NE(r.BriefReport().find("INFEASIBLE"), std::string::npos);
}

void ExpectIdentical(const Result& a, const Result& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.nlopt_status, b.nlopt_status);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.x, b.x);  // exact: bit-identical doubles
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.constraints, b.constraints);
  EXPECT_EQ(a.nlopt_point.x, b.nlopt_point.x);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].x, b.history[i].x) << "evaluation " << i;
    EXPECT_EQ(a.history[i].value, b.history[i].value) << "evaluation " << i;
  }
}

Result ConstrainedRosenbrock() {
  // Rosenbrock inside the disc x^2 + y^2 <= 1.5 (optimum on the boundary).
  const Constraint disc = [](const Vec& x) { return x[0] * x[0] + x[1] * x[1] - 1.5; };
  Options o;
  o.max_evaluations = 400;
  o.xtol_rel_scaled = 1e-8;
  return Minimise({Free("x", -1.0, 0.5), Free("y", 0.5, 0.5)}, Smooth(Rosenbrock), {disc}, o);
}

TEST(Minimise, DeterministicSeriallyAndInParallel) {
  const Result first = ConstrainedRosenbrock();
  ASSERT_GT(first.evaluations, 50);
  ExpectIdentical(first, ConstrainedRosenbrock());

  std::vector<Result> parallel(4);
  std::vector<std::thread> threads;
  for (Result& r : parallel) threads.emplace_back([&r] { r = ConstrainedRosenbrock(); });
  for (std::thread& t : threads) t.join();
  for (const Result& r : parallel) ExpectIdentical(first, r);
}

TEST(Minimise, ExceptionsFromTheObjectivePropagate) {
  const Objective throws = [](const Vec& x) -> Evaluation {
    if (x[0] > 0.5) throw std::logic_error("model table index out of range");
    return {true, x[0], ""};
  };
  try {
    Minimise({Free("x", 0.0)}, throws, {}, Options{});
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "model table index out of range");
  }
}

TEST(Options, ValidateNamesTheField) {
  EXPECT_EQ(Options{}.Validate(), "");
  auto message = [](auto edit) {
    Options o;
    edit(o);
    return o.Validate();
  };
  EXPECT_EQ(message([](Options& o) { o.max_evaluations = 0; }),
            "Options.max_evaluations = 0: expected an evaluation budget of at least 1.");
  EXPECT_NE(message([](Options& o) { o.xtol_rel_scaled = -1; }).find("Options.xtol_rel_scaled"),
            std::string::npos);
  EXPECT_NE(message([](Options& o) { o.ftol_rel = NAN; }).find("Options.ftol_rel"),
            std::string::npos);
  EXPECT_EQ(message([](Options& o) { o.initial_step_scaled = 0; }),
            "Options.initial_step_scaled = 0: expected a positive initial trust radius in scaled variables.");
  EXPECT_NE(message([](Options& o) {
              o.constraint_tolerance = -1e-3;
            }).find("Options.constraint_tolerance = -0.001"),
            std::string::npos);
  EXPECT_NE(
      message([](Options& o) { o.failure_penalty = INFINITY; }).find("Options.failure_penalty"),
      std::string::npos);
}

template <class Fn>
std::string InvalidArgumentText(Fn fn) {
  return test_support::InvalidArgumentText(fn, "(no std::invalid_argument)");
}

TEST(Minimise, BadInputThrowsNamingTheCulprit) {
  const Objective f = Smooth(SumOfSquares);
  Options bad;
  bad.max_evaluations = -3;
  EXPECT_EQ(InvalidArgumentText([&] {
              Minimise({Free("x", 0), Free("y", 0)}, f, {}, bad);
            }),
            "Options.max_evaluations = -3: expected an evaluation budget of at least 1.");
  EXPECT_EQ(InvalidArgumentText([&] {
              Minimise({Free("eta1", 0, 0.0), Free("y", 0)}, f, {}, {});
            }),
            "Variable 'eta1': scale is 0; it must be positive and finite.");
  Variable h = Free("H_klb", 30.0);
  h.upper = 25.0;
  EXPECT_EQ(InvalidArgumentText([&] {
              Minimise({h, Free("y", 0)}, f, {}, {});
            }),
            "Variable 'H_klb': initial 30 lies outside its bounds [-inf, 25].");
  h.lower = 25.0;
  EXPECT_EQ(InvalidArgumentText([&] {
              Minimise({h, Free("y", 0)}, f, {}, {});
            }),
            "Variable 'H_klb': lower 25 is not below upper 25.");
  EXPECT_EQ(InvalidArgumentText([&] { Minimise({}, f, {}, {}); }),
            "Minimise: no variables were given.");
}

TEST(TerminalProgress, WritesOneFinalLineWhenNotATerminal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  const auto print = TerminalProgress("ss3_head basic", file);
  print(Progress{1, std::nullopt, 0.41, true, false});
  print(Progress{2, 0.3412, 0.3551, true, false});
  print(Progress{57, 0.3412, 0.3551, true, true});
  std::rewind(file);
  char buffer[256] = {};
  const size_t n = std::fread(buffer, 1, sizeof buffer - 1, file);
  std::fclose(file);
  EXPECT_EQ(std::string(buffer, n), "  [ss3_head basic] eval 57  best 0.3412  last 0.3551\n");
}

TEST(ResultCodeName, NamesNloptCodes) {
  EXPECT_EQ(ResultCodeName(4), "NLOPT_XTOL_REACHED");
  EXPECT_EQ(ResultCodeName(5), "NLOPT_MAXEVAL_REACHED");
  EXPECT_EQ(ResultCodeName(-4), "NLOPT_ROUNDOFF_LIMITED");
  EXPECT_EQ(ResultCodeName(-5), "NLOPT_FORCED_STOP");
}

}  // namespace
}  // namespace smc::opt
