#include "tests/periscope/printed_designs.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/session.h"

#include <gtest/gtest.h>

#include "models/model_loader.h"
#include "pipeline/common/parallel_map.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace {

using test_support::CheapSea;  // 16 components, scales of the order calibrated
using test_support::CheapSetup;
using test_support::Model6kt;

TEST(OptimiseDesign, FeasibleAndNoWorseThanTheInitialDesign) {
  const OptimisedDesign r = OptimiseDesign(
      Model6kt(), CheapSea(0), PrintedInitialDesign(Scheme::kSmcBasic), CheapSetup(14, 1e-5));
  ASSERT_TRUE(r.optimiser.initial_ok) << r.optimiser.BriefReport();
  EXPECT_TRUE(r.optimiser.feasible);
  EXPECT_TRUE(r.constraint_met) << r.flag;
  EXPECT_TRUE(r.flag.empty()) << r.flag;
  EXPECT_LE(r.optimiser.value, r.optimiser.initial_value);
  EXPECT_LE(r.optimiser.evaluations, 14);
  EXPECT_FALSE(r.optimiser.nlopt_status.empty());
  // The code follows NLopt's: the budget of 14 evaluations, or a tolerance reached before it.
  EXPECT_STREQ(opt::ToString(r.optimiser.status),
               r.optimiser.nlopt_status == "NLOPT_MAXEVAL_REACHED" ? "max_evaluations" : "converged");
  ASSERT_TRUE(r.optimised_report.ok()) << r.optimised_report.message;
  EXPECT_LT(r.optimised_report.max_real_eigenvalue, -0.01);
  EXPECT_EQ(r.variables.size(), VariableNames(Scheme::kSmcBasic).size());
}

TEST(OptimiseDesign, ABrokenConstraintIsFlagged) {
  OptimisationSetup s = CheapSetup(14, 1e-5);
  s.max_real_eigenvalue = -5.0;  // no sliding surface near the printed one is this fast
  s.options.max_evaluations = 6;
  const OptimisedDesign r =
      OptimiseDesign(Model6kt(), CheapSea(0), PrintedInitialDesign(Scheme::kSmcBasic), s);
  // Six evaluations from the printed surface (eigenvalues -0.87 +- 0.51i) cannot reach -5.
  ASSERT_FALSE(r.constraint_met);
  EXPECT_FALSE(r.flag.empty());
  EXPECT_NE(r.flag.find("constraint"), std::string::npos) << r.flag;
}

TEST(OptimiseDesign, FullStateVariablesAndScales) {
  const auto v = DesignVariables(PrintedInitialDesign(Scheme::kFullStateFeedforward));
  ASSERT_EQ(v.size(), 7u);
  EXPECT_EQ(v[0].name, "log10_Q_w");
  EXPECT_DOUBLE_EQ(v[0].scale, 0.5);
  EXPECT_EQ(v[6].name, "w_co_rad_s");
  EXPECT_DOUBLE_EQ(*v[6].lower, 0.02);
}

TEST(OptimiseDesign, DeterministicSerialAndParallel) {
  const std::vector<int> idx = {0, 1};
  auto run = [&](int i) {
    return OptimiseDesign(Model6kt(), CheapSea(i), PrintedInitialDesign(Scheme::kSmcBasic),
                          CheapSetup(14, 1e-5));
  };
  const auto serial = ParallelMap(idx, 1, run);
  const auto parallel = ParallelMap(idx, 2, run);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(serial[i].optimiser.x, parallel[i].optimiser.x);
    EXPECT_EQ(serial[i].optimiser.value, parallel[i].optimiser.value);
    EXPECT_EQ(serial[i].optimiser.evaluations, parallel[i].optimiser.evaluations);
    EXPECT_EQ(serial[i].optimised_metrics.rms_error_ft, parallel[i].optimised_metrics.rms_error_ft);
  }
  EXPECT_NE(serial[0].optimiser.x, serial[1].optimiser.x);  // different seas, different optima
}

TEST(OptimiseDesign, SessionComputesOnce) {
  Session session;
  OptimisationSetup s = CheapSetup(14, 1e-5);
  s.options.max_evaluations = 4;
  const SeaCase sea = CheapSea(0);
  const Design d = PrintedInitialDesign(Scheme::kSmcBasic);
  const std::vector<int> callers = {0, 1, 2, 3};
  const auto ptrs =
      ParallelMap(callers, 2, [&](int) { return &session.Optimisation(Model6kt(), sea, d, s); });
  EXPECT_EQ(session.optimisations(), 1u);
  for (const auto* p : ptrs) EXPECT_EQ(p, ptrs[0]);
  // Any input changes the key.
  OptimisationSetup s2 = s;
  s2.max_real_eigenvalue = -0.02;
  EXPECT_NE(OptimisationKey(sea, d, s), OptimisationKey(sea, d, s2));
  SeaCase sea2 = sea;
  sea2.spec.realisation.seed += 1;
  EXPECT_NE(OptimisationKey(sea, d, s), OptimisationKey(sea2, d, s));
  s2 = s;
  s2.label = "another label";  // not an input
  EXPECT_EQ(OptimisationKey(sea, d, s), OptimisationKey(sea, d, s2));
}

}  // namespace
}  // namespace smc::periscope
