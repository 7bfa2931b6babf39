// The session (session.h; pipeline/periscope/session.h): entries keyed on content, not on a path;
// computed once per session; two sessions share nothing.
#include "pipeline/periscope/session.h"

#include <gtest/gtest.h>

#include "models/model_loader.h"
#include "tests/periscope/printed_designs.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace {

using test_support::Model6kt;

Case CheapCase() {  // 16 components: a cheap wave field
  waves::RealisationOptions ro;
  ro.components = 16;
  Case c = ChapterCases(ro, 1)[0];
  c.scales = {4.0, 0.5};
  return c;
}

Protocol Settle50To150sRtol1e4() {
  Protocol p;
  p.settle_s = 50.0;
  p.t_end_s = 150.0;
  p.rtol = 1e-4;
  return p;
}

TEST(Session, ModelKeyIsTheContentNotTheFile) {
  SuboffModel renamed = Model6kt();
  renamed.source_file = "/elsewhere/copy_of_suboff.yaml";
  renamed.name = "a copy";
  EXPECT_EQ(ModelKey(renamed), ModelKey(Model6kt()));
  SuboffModel changed = Model6kt();
  changed.A(1, 1) *= 1.0 + 1e-12;  // one coefficient, in its 13th digit
  EXPECT_NE(ModelKey(changed), ModelKey(Model6kt()));
  changed = Model6kt();
  changed.second_order.c2_per_ft += 1e-9;
  EXPECT_NE(ModelKey(changed), ModelKey(Model6kt()));
  changed = Model6kt();
  changed.hull.gravity_ft_s2 = 32.2;
  EXPECT_NE(ModelKey(changed), ModelKey(Model6kt()));
}

TEST(Session, WaveFieldsAreSharedPerModelContentAndRealisation) {
  Session session;
  const Case c = CheapCase();
  const SeaCase a = session.Sea(Model6kt(), c);
  SuboffModel renamed = Model6kt();
  renamed.source_file = "/elsewhere/copy.yaml";
  Case rescaled = c;
  rescaled.scales = {1.0, 1.0};  // the scales are not part of the field
  const SeaCase b = session.Sea(renamed, rescaled);
  EXPECT_EQ(a.field.get(), b.field.get());
  EXPECT_EQ(b.spec.scales.first_order, 1.0);  // the case keeps its own scales
  EXPECT_EQ(session.wave_fields(), 1u);
  Case reseeded = c;
  reseeded.realisation.seed += 1;
  EXPECT_NE(session.Sea(Model6kt(), reseeded).field.get(), a.field.get());
  SuboffModel changed = Model6kt();
  changed.speed_ft_s *= 1.001;
  EXPECT_NE(session.Sea(changed, c).field.get(), a.field.get());
  EXPECT_EQ(session.wave_fields(), 3u);
  Session other;  // nothing is shared between sessions
  EXPECT_NE(other.Sea(Model6kt(), c).field.get(), a.field.get());
}

TEST(Session, SpreadIsComputedOnceAndEqualsTheDirectEvaluation) {
  Session session;
  const SeaCase sea = session.Sea(Model6kt(), CheapCase());
  const std::vector<SeaCase> members =
      session.SpreadMembers(Model6kt(), sea, SpreadOptions{2, 1000});
  ASSERT_EQ(members.size(), 2u);
  EXPECT_NE(members[0].spec.realisation.seed, members[1].spec.realisation.seed);
  const Design d = PrintedInitialDesign(Scheme::kSmcBasic);
  const DesignSpread& s1 =
      session.Spread(Model6kt(), members, d, Settle50To150sRtol1e4(), ObjectiveKind::kRmsAboutMean);
  const DesignSpread& s2 =
      session.Spread(Model6kt(), members, d, Settle50To150sRtol1e4(), ObjectiveKind::kRmsAboutMean);
  EXPECT_EQ(&s1, &s2);
  EXPECT_EQ(session.spreads(), 1u);
  const DesignSpread direct =
      EvaluateSpread(Model6kt(), members, d, Settle50To150sRtol1e4(), ObjectiveKind::kRmsAboutMean);
  ASSERT_EQ(direct.members.size(), s1.members.size());
  for (std::size_t j = 0; j < direct.members.size(); ++j)
    EXPECT_EQ(direct.members[j].rms_error_ft, s1.members[j].rms_error_ft);
  Protocol tighter = Settle50To150sRtol1e4();
  tighter.rtol = 1e-5;
  EXPECT_NE(&session.Spread(Model6kt(), members, d, tighter, ObjectiveKind::kRmsAboutMean), &s1);
  EXPECT_EQ(session.spreads(), 2u);
}

}  // namespace
}  // namespace smc::periscope
