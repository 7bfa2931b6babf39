// Protocol of the search (docs/periscope_depth.md): sea fixed or redrawn per evaluation, the
// evaluation trace, and SLSQP beside COBYLA.
#include <gtest/gtest.h>

#include <set>

#include "models/model_loader.h"
#include "pipeline/periscope/optimise_design.h"
#include "tests/periscope/printed_designs.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace {

using test_support::Model6kt;

using test_support::CheapSea;  // 16 components, scales of the order calibrated

OptimisationSetup Cheap(SeaPerEvaluation p) {
  OptimisationSetup s;
  s.search.settle_s = 50.0;
  s.search.t_end_s = 150.0;
  s.search.rtol = 1e-4;
  s.reporting = s.search;
  s.options.max_evaluations = 8;
  s.max_real_eigenvalue = -0.01;
  s.sea_per_evaluation = p;
  return s;
}

TEST(EvaluationSeed, FirstIsTheStreamSeedOthersDistinct) {
  EXPECT_EQ(EvaluationSeed(7, 0), 7u);
  std::set<std::uint64_t> seen;
  for (std::uint64_t s : {1u, 2u, 3u})
    for (int k = 0; k < 200; ++k) seen.insert(EvaluationSeed(s, k));
  EXPECT_EQ(seen.size(), 600u);
  EXPECT_NE(EvaluationSeed(1, 1), EvaluationSeed(2, 1));
}

TEST(SearchProtocol, FixedTraceIsTheHistoryInOneSea) {
  const SeaCase sea = CheapSea(0);
  const OptimisedDesign r = OptimiseDesign(Model6kt(), sea, PrintedInitialDesign(Scheme::kSmcBasic),
                                           Cheap(SeaPerEvaluation::kFixed));
  ASSERT_EQ(r.trace.size(), r.optimiser.history.size());
  for (const TraceEntry& t : r.trace) {
    EXPECT_EQ(t.seed, sea.spec.realisation.seed);
    EXPECT_EQ(t.x, r.optimiser.history[t.index].x);
    if (t.ok) {
      EXPECT_TRUE(std::isfinite(t.mean_depth_ft));
    }
  }
  ASSERT_GE(r.best_seen, 0);
  for (const TraceEntry& t : r.trace)
    if (t.feasible) {
      EXPECT_LE(r.trace[r.best_seen].rms_error_ft, t.rms_error_ft);
    }
  // Fixed: the first evaluation of the initial design is the same number as evaluating it again.
  const Evaluation again = Evaluate(Model6kt(), sea, PrintedInitialDesign(Scheme::kSmcBasic),
                                    Cheap(SeaPerEvaluation::kFixed).search);
  EXPECT_DOUBLE_EQ(r.trace[0].rms_error_ft, again.metrics.rms_about_mean_ft);
}

TEST(SearchProtocol, RedrawGivesEveryEvaluationItsOwnRealisationFirstTheCasesOwn) {
  const SeaCase sea = CheapSea(0);
  const Design d0 = PrintedInitialDesign(Scheme::kSmcBasic);
  const OptimisedDesign fixed =
      OptimiseDesign(Model6kt(), sea, d0, Cheap(SeaPerEvaluation::kFixed));
  const OptimisedDesign redraw =
      OptimiseDesign(Model6kt(), sea, d0, Cheap(SeaPerEvaluation::kRedraw));
  ASSERT_GE(redraw.trace.size(), 3u);
  std::set<std::uint64_t> seeds;
  for (const TraceEntry& t : redraw.trace) {
    EXPECT_EQ(t.seed, EvaluationSeed(sea.spec.realisation.seed, t.index));
    seeds.insert(t.seed);
  }
  EXPECT_EQ(seeds.size(), redraw.trace.size());
  // Evaluation 0 (the initial design, the case's own sea) is the same under both protocols.
  EXPECT_DOUBLE_EQ(redraw.trace[0].rms_error_ft, fixed.trace[0].rms_error_ft);
  // Evaluation k of redraw is the design it names in realisation seed(s, k), reproduced alone.
  const TraceEntry& t = redraw.trace[2];
  SeaCase drawn = sea;
  drawn.spec.realisation.seed = t.seed;
  drawn.field = BuildWaveField(Model6kt(), drawn.spec);
  const Evaluation e =
      Evaluate(Model6kt(), drawn, FromVector(d0, t.x), Cheap(SeaPerEvaluation::kRedraw).search);
  ASSERT_TRUE(e.ok());
  EXPECT_DOUBLE_EQ(t.rms_error_ft, e.metrics.rms_about_mean_ft);
  // and differs from the same design in the case's own sea (another realisation).
  const Evaluation own =
      Evaluate(Model6kt(), sea, FromVector(d0, t.x), Cheap(SeaPerEvaluation::kRedraw).search);
  EXPECT_NE(t.rms_error_ft, own.metrics.rms_about_mean_ft);
  // Deterministic.
  const OptimisedDesign again =
      OptimiseDesign(Model6kt(), sea, d0, Cheap(SeaPerEvaluation::kRedraw));
  EXPECT_EQ(again.optimiser.x, redraw.optimiser.x);
  EXPECT_EQ(again.best_seen, redraw.best_seen);
}

TEST(SearchProtocol, SqpRunsTheSameProblemWithFiniteDifferences) {
  OptimisationSetup s = Cheap(SeaPerEvaluation::kFixed);
  s.options.algorithm = opt::Algorithm::kSlsqp;
  s.options.fd_step_scaled = 0.05;
  s.options.max_evaluations = 2 * (1 + static_cast<int>(VariableNames(Scheme::kSmcBasic).size()));
  const OptimisedDesign r =
      OptimiseDesign(Model6kt(), CheapSea(0), PrintedInitialDesign(Scheme::kSmcBasic), s);
  EXPECT_LE(r.optimiser.evaluations, s.options.max_evaluations);
  EXPECT_GE(r.optimiser.evaluations, 1 + static_cast<int>(VariableNames(Scheme::kSmcBasic).size()));
  EXPECT_EQ(r.trace.size(), r.optimiser.history.size());
  EXPECT_TRUE(r.optimiser.feasible);
  EXPECT_LE(r.optimiser.value, r.optimiser.initial_value);
  // The finite differences: evaluation 1 moves the first variable alone by fd_step * scale.
  const auto& x0 = r.trace[0].x;
  const auto& x1 = r.trace[1].x;
  EXPECT_NEAR(std::abs(x1[0] - x0[0]), 0.05 * r.variables[0].scale, 1e-12);
  for (std::size_t i = 1; i < x0.size(); ++i) EXPECT_EQ(x1[i], x0[i]);
}

}  // namespace
}  // namespace smc::periscope
