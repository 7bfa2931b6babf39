// Replicate searches (replicates.h; docs/periscope_depth.md).
#include "pipeline/periscope/replicates.h"
#include "pipeline/periscope/session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "models/model_loader.h"
#include "tests/periscope/printed_designs.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace {

using test_support::CheapSea;
using test_support::CheapSetup;
using test_support::Model6kt;

TEST(Replicates, PercentileIsMidRankAndPlacesTheTails) {
  const std::vector<double> v = {0.1, 0.2, 0.3, 0.4, NAN};
  EXPECT_DOUBLE_EQ(PercentileOf(0.25, v), 50.0);
  EXPECT_DOUBLE_EQ(PercentileOf(0.2, v), 37.5);  // one below, one equal: (1 + 0.5) / 4
  EXPECT_DOUBLE_EQ(PercentileOf(0.05, v), 0.0);
  EXPECT_DOUBLE_EQ(PercentileOf(0.9, v), 100.0);
  EXPECT_TRUE(std::isnan(PercentileOf(0.2, {NAN})));
  EXPECT_TRUE(std::isnan(PercentileOf(NAN, v)));
}

TEST(Replicates, StreamSeedsAreTheCasesOwnThenDistinct) {
  EXPECT_EQ(ReplicateSeed(3, 0), 3u);
  std::set<std::uint64_t> seeds;
  for (int r = 0; r < 100; ++r) {
    seeds.insert(ReplicateSeed(3, r));
    for (int k = 1; k < 50; ++k) EXPECT_NE(ReplicateSeed(3, r), EvaluationSeed(3, k));
  }
  EXPECT_EQ(seeds.size(), 100u);
}

ProtocolDistribution Distribution(SeaPerEvaluation p, std::vector<double> ratios) {
  ProtocolDistribution d;
  d.protocol = p;
  for (double r : ratios) {
    ReplicateSearch s;
    s.ratio = r;
    d.searches.push_back(s);
  }
  d.ratio = Summarise(ratios);
  return d;
}

TEST(Replicates, VerdictPicksTheProtocolThatPlacesTheRatioNearestItsMiddle) {
  ReplicateStudy st;
  st.protocols = {Distribution(SeaPerEvaluation::kFixed, {0.9, 0.95, 1.0, 1.0}),
                  Distribution(SeaPerEvaluation::kRedraw, {0.3, 0.5, 0.6, 0.8})};
  const Verdict v = BestPlacing(0.55, st);
  EXPECT_EQ(v.protocol, "redraw");
  EXPECT_DOUBLE_EQ(v.percentile, 50.0);
  EXPECT_TRUE(v.middle);
  EXPECT_EQ(BestPlacing(0.1, st).protocol, "none");
  EXPECT_EQ(BestPlacing(0.97, st).protocol, "fixed");
  EXPECT_NE(PlaceInWords(0.1, st.protocols[1]).find("below every one of the 4"), std::string::npos);
  EXPECT_NE(PlaceInWords(0.55, st.protocols[1]).find("percentile 50"), std::string::npos);
}

TEST(Replicates, ReplicateZeroFixedIsTheSearchItselfOthersHaveTheirOwnSea) {
  const SeaCase sea = CheapSea(0);
  const Design d0 = PrintedInitialDesign(Scheme::kSmcBasic);
  const OptimisedDesign direct = OptimiseDesign(Model6kt(), sea, d0, CheapSetup(6, 1e-4));
  Session session;
  const ReplicateSearch r0 =
      RunReplicate(Model6kt(), sea, d0, CheapSetup(6, 1e-4), SeaPerEvaluation::kFixed, 0, session);
  ASSERT_TRUE(r0.ok) << r0.status;
  EXPECT_EQ(r0.stream_seed, sea.spec.realisation.seed);
  EXPECT_DOUBLE_EQ(r0.first_draw_rms_ft, direct.trace.front().rms_error_ft);
  EXPECT_DOUBLE_EQ(r0.best_seen_rms_ft, direct.trace[direct.best_seen].rms_error_ft);
  EXPECT_DOUBLE_EQ(r0.ratio, r0.best_seen_rms_ft / r0.first_draw_rms_ft);
  EXPECT_LE(r0.ratio, 1.0);  // fixed: the first draw is one of the evaluations seen
  const ReplicateSearch r1 =
      RunReplicate(Model6kt(), sea, d0, CheapSetup(6, 1e-4), SeaPerEvaluation::kFixed, 1, session);
  EXPECT_EQ(r1.stream_seed, ReplicateSeed(sea.spec.realisation.seed, 1));
  EXPECT_NE(r1.first_draw_rms_ft, r0.first_draw_rms_ft);  // another realisation
  const ReplicateSearch w1 =
      RunReplicate(Model6kt(), sea, d0, CheapSetup(6, 1e-4), SeaPerEvaluation::kRedraw, 1, session);
  EXPECT_DOUBLE_EQ(w1.first_draw_rms_ft, r1.first_draw_rms_ft);  // the same first draw
  // The distance is 0 exactly when the best seen is the first evaluation (the initial design).
  EXPECT_EQ(w1.scaled_distance == 0.0, w1.best_seen_index == 0) << w1.scaled_distance;
}

// Two threads give the replicates one after another would: each is a pure function of its seeds.
TEST(Replicates, StudyOnTwoThreadsEqualsTheSearchesRunSerially) {
  const SeaCase sea = CheapSea(0);
  const Design d0 = PrintedInitialDesign(Scheme::kSmcBasic);
  OptimisationSetup s = CheapSetup(6, 1e-4);
  s.options.max_evaluations = 4;
  const ReplicateOptions two{2, {SeaPerEvaluation::kFixed, SeaPerEvaluation::kRedraw}, 2};
  Session session;
  const ReplicateStudy& st = session.Replicates(Model6kt(), sea, d0, s, two);
  ASSERT_EQ(st.protocols.size(), 2u);
  for (const ProtocolDistribution& d : st.protocols) {
    ASSERT_EQ(d.searches.size(), 2u);
    for (int r = 0; r < 2; ++r) {
      const ReplicateSearch serial = RunReplicate(Model6kt(), sea, d0, s, d.protocol, r, session);
      EXPECT_EQ(d.searches[r].ratio, serial.ratio);
      EXPECT_EQ(d.searches[r].best_seen_x, serial.best_seen_x);
      EXPECT_EQ(d.searches[r].stream_seed, serial.stream_seed);
    }
  }
  EXPECT_EQ(&st, &session.Replicates(Model6kt(), sea, d0, s, two));  // computed once
  EXPECT_EQ(session.replicate_studies(), 1u);
}

}  // namespace
}  // namespace smc::periscope
