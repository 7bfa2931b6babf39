#include "pipeline/periscope/realisation_spread.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "models/model_loader.h"
#include "tests/periscope/printed_designs.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace {

using test_support::Model6kt;

Protocol Settle50To150sRtol1e5() {
  Protocol p;
  p.settle_s = 50.0;
  p.t_end_s = 150.0;
  p.rtol = 1e-5;
  return p;
}

std::vector<SeaCase> Members(int m) {  // a cheap sea: 16 components, scales of the calibrated order
  waves::RealisationOptions ro;
  ro.components = 16;
  Case spec = ChapterCases(ro, 1)[0];
  spec.scales = {4.0, 0.5};
  std::vector<SeaCase> out;
  for (const Case& c : EnsembleMembers(spec, SpreadOptions{m, 1000}))
    out.push_back(MakeSeaCase(Model6kt(), c));
  return out;
}

TEST(RealisationSpread, SummaryOfKnownValues) {
  const Spread s = Summarise({4.0, 1.0, NAN, 3.0, 2.0, 5.0});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(2.5));  // sum of squares 10 over n - 1 = 4
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_DOUBLE_EQ(s.p10, 1.4);  // 0.1 * 4 = 0.4 of the way from 1 to 2
  EXPECT_DOUBLE_EQ(s.p90, 4.6);
  const Spread none = Summarise({NAN});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_EQ(Locate(1.0, none), "not comparable");
  EXPECT_EQ(Locate(0.5, s), "below the minimum");
  EXPECT_EQ(Locate(1.2, s), "between the minimum and the 10th percentile");
  EXPECT_EQ(Locate(3.0, s), "between the 10th and 90th percentiles");
  EXPECT_EQ(Locate(4.8, s), "between the 90th percentile and the maximum");
  EXPECT_EQ(Locate(5.5, s), "above the maximum");
}

TEST(RealisationSpread, MembersShiftTheSeedAndKeepEverythingElse) {
  Case spec = CaseByName("ss4_beam");
  spec.realisation.seed = 4;
  spec.realisation.components = 24;
  spec.scales = {1.5, 2.0};
  const auto m = EnsembleMembers(spec, SpreadOptions{3, 1000});
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].realisation.seed, 4u);  // member 0 is the case itself
  EXPECT_EQ(m[1].realisation.seed, 1004u);
  EXPECT_EQ(m[2].realisation.seed, 2004u);
  for (const Case& c : m) {
    EXPECT_EQ(c.name, "ss4_beam");
    EXPECT_EQ(c.realisation.components, 24);
    EXPECT_EQ(c.scales.first_order, 1.5);
    EXPECT_EQ(c.scales.suction, 2.0);
  }
  EXPECT_THROW(EnsembleMembers(spec, SpreadOptions{1, 1000}), std::invalid_argument);
  EXPECT_THROW(EnsembleMembers(spec, SpreadOptions{4, 0}), std::invalid_argument);
}

TEST(RealisationSpread, MemberZeroIsTheCaseAndOthersDiffer) {
  const auto members = Members(4);
  const Design d = PrintedInitialDesign(Scheme::kSmcBasic);
  const DesignSpread s =
      EvaluateSpread(Model6kt(), members, d, Settle50To150sRtol1e5(), ObjectiveKind::kRmsAboutMean);
  ASSERT_EQ(s.members.size(), 4u);
  ASSERT_EQ(s.failed, 0) << s.status[0];
  const ErrorMetrics alone = Score(Evaluate(Model6kt(), members[0], d, Settle50To150sRtol1e5()),
                                   ObjectiveKind::kRmsAboutMean);
  EXPECT_EQ(s.members[0].rms_error_ft, alone.rms_error_ft);
  EXPECT_EQ(s.members[0].mean_depth_ft, alone.mean_depth_ft);
  // Another realisation of the same sea is another sample: the RMS differs.
  int distinct = 0;
  for (int j = 1; j < 4; ++j) distinct += std::abs(s.members[j].rms_error_ft - alone.rms_error_ft) > 1e-6;
  EXPECT_EQ(distinct, 3);
  // The summary is of these members: n, extremes and mean recomputed here.
  EXPECT_EQ(s.rms_error_ft.n, 4);
  double lo = s.members[0].rms_error_ft, hi = lo, sum = 0.0;
  for (const ErrorMetrics& m : s.members) {
    lo = std::min(lo, m.rms_error_ft);
    hi = std::max(hi, m.rms_error_ft);
    sum += m.rms_error_ft;
  }
  EXPECT_EQ(s.rms_error_ft.min, lo);
  EXPECT_EQ(s.rms_error_ft.max, hi);
  EXPECT_NEAR(s.rms_error_ft.mean, sum / 4.0, 1e-12);
  EXPECT_LT(s.rms_error_ft.min, s.rms_error_ft.max);  // the 3 distinct members above
  // Deterministic: the same inputs give the same numbers.
  const DesignSpread again =
      EvaluateSpread(Model6kt(), members, d, Settle50To150sRtol1e5(), ObjectiveKind::kRmsAboutMean);
  for (int j = 0; j < 4; ++j) EXPECT_EQ(again.members[j].rms_error_ft, s.members[j].rms_error_ft);
}

TEST(RealisationSpread, PairedRatioOfADesignWithItselfIsOne) {
  const auto members = Members(3);
  const Design d = PrintedInitialDesign(Scheme::kSmcBasic);
  const DesignSpread s = EvaluateSpread(Model6kt(), members, d, Settle50To150sRtol1e5(),
                                        ObjectiveKind::kRmsAboutCommand);
  const Spread r = PairedRmsRatio(s, s);
  EXPECT_EQ(r.n, 3);
  EXPECT_DOUBLE_EQ(r.min, 1.0);
  EXPECT_DOUBLE_EQ(r.max, 1.0);
  DesignSpread shorter = s;
  shorter.members.pop_back();
  EXPECT_THROW(PairedRmsRatio(s, shorter), std::invalid_argument);
}

TEST(RealisationSpread, AFailedMemberIsCountedNotAveraged) {
  auto members = Members(3);
  members[1].spec.scales = {400.0, 0.0};  // a sea no design survives
  const DesignSpread s =
      EvaluateSpread(Model6kt(), members, PrintedInitialDesign(Scheme::kSmcBasic),
                     Settle50To150sRtol1e5(), ObjectiveKind::kRmsAboutMean);
  EXPECT_EQ(s.failed, 1);
  EXPECT_NE(s.status[1], "ok");
  EXPECT_TRUE(std::isnan(s.members[1].rms_error_ft));
  EXPECT_EQ(s.rms_error_ft.n, 2);
  // The failing run says how long it lasted (the optimiser grades its penalty by it).
  const Evaluation bad = Evaluate(Model6kt(), members[1], PrintedInitialDesign(Scheme::kSmcBasic),
                                  Settle50To150sRtol1e5());
  EXPECT_FALSE(bad.ok());
  EXPECT_GE(bad.survived_s, 0.0);
  EXPECT_LT(bad.survived_s, Settle50To150sRtol1e5().t_end_s);
  const Evaluation good = Evaluate(Model6kt(), members[0], PrintedInitialDesign(Scheme::kSmcBasic),
                                   Settle50To150sRtol1e5());
  ASSERT_TRUE(good.ok()) << good.message;
  EXPECT_DOUBLE_EQ(good.survived_s, Settle50To150sRtol1e5().t_end_s);
}

}  // namespace
}  // namespace smc::periscope
