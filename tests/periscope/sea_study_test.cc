// Issue 20: the joint calibration on closed-form landscapes, the structure's options as the
// periscope stage builds them, and the ranking rule of the sea study (docs/sea_study.md).
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/periscope/joint_calibration.h"
#include "pipeline/periscope/sea_study.h"
#include "tests/periscope/printed_designs.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace sea_study {  // named: the test sources are one unity translation unit

using test_support::Model6kt;

// mean = 55 + 2 a - 3 b, rms = c_t a (one design per table: c_t differs), no runs.
JointEvaluator Landscape(const std::vector<double>& c) {
  return [c](const WaveScales& s) {
    JointPoint p;
    for (double ct : c) {
      p.achieved.push_back({55.0 + 2.0 * s.first_order - 3.0 * s.suction, ct * s.first_order, 0.0});
      p.status.push_back("ok");
    }
    return p;
  };
}

std::vector<JointTarget> Targets(const std::vector<double>& c, double a, double b) {
  std::vector<JointTarget> t;
  int table = 15;
  for (double ct : c) t.push_back({table++, Design{}, ObjectiveKind::kRmsAboutMean, 55.0 + 2 * a - 3 * b, ct * a});
  return t;
}

TEST(JointCalibration, RecoversConsistentScales) {
  const std::vector<double> c = {0.5, 1.5, 2.0};
  CalibrationOptions o;
  o.max_iterations = 60;
  const CalibrationResult r = CalibrateJointWith(Landscape(c), Targets(c, 2.0, 0.5), o, JointOptions{});
  EXPECT_NEAR(r.scales.first_order, 2.0, 0.02);
  EXPECT_NEAR(r.scales.suction, 0.5, 0.02);
  ASSERT_EQ(r.joint.size(), 3u);
  EXPECT_EQ(r.joint[1].table, 16);
  EXPECT_LT(r.mismatch, 1e-2);
}

TEST(JointCalibration, OverDeterminedFitLeavesAResidual) {
  const std::vector<double> c = {0.5, 1.5, 2.0};
  std::vector<JointTarget> t = Targets(c, 2.0, 0.5);
  t[2].rms_ft *= 3.0;  // no pair meets all three
  const CalibrationResult r = CalibrateJointWith(Landscape(c), t, CalibrationOptions{}, JointOptions{});
  EXPECT_EQ(r.status, CalibrationStatus::kTargetsNotMet);
  EXPECT_GT(r.mismatch, 1.0);
  EXPECT_NE(r.message.find("Table 17"), std::string::npos);
}

TEST(JointCalibration, FailedRunsAreNeverChosen) {
  const std::vector<double> c = {1.0};
  JointEvaluator e = [](const WaveScales& s) {
    JointPoint p;
    const bool ok = s.first_order < 4.0;
    p.achieved.push_back({ok ? 55.0 + s.first_order : NAN, ok ? s.first_order : NAN, 0.0});
    p.status.push_back(ok ? "ok" : "left_envelope");
    return p;
  };
  const CalibrationResult r = CalibrateJointWith(e, {{15, Design{}, ObjectiveKind::kRmsAboutMean, 60.0, 5.0}},
                                                 CalibrationOptions{}, JointOptions{});
  EXPECT_LT(r.scales.first_order, 4.0);
  EXPECT_GT(r.failed_evaluations, 0);
}

TEST(SeaStructure, DescribeNamesWhatDiffersFromTheBaseline) {
  SeaStructure s;
  EXPECT_TRUE(s.IsBaseline());
  EXPECT_EQ(s.Describe(), "baseline");
  s.control_hold_s = 0.1;
  s.suction_depth = SuctionDepth::kAtCommand;
  EXPECT_EQ(s.Describe(), "suction_depth: at_command; control_hold_s: 0.1");
  s.control_hold_s = -1.0;
  EXPECT_NE(s.Validate(), "");
}

TEST(SeaStructure, PiersonMoskowitzPeriods) {
  EXPECT_NEAR(SeaStateOf(3, SeaStatePeriods::kPiersonMoskowitz).modal_period_s, 4.68, 0.01);
  EXPECT_NEAR(SeaStateOf(4, SeaStatePeriods::kPiersonMoskowitz).modal_period_s, 6.84, 0.01);
  EXPECT_EQ(SeaStateOf(3, SeaStatePeriods::kBales1983).modal_period_s, 7.5);
  EXPECT_EQ(SeaStateOf(4, SeaStatePeriods::kPiersonMoskowitz).hs_m, 1.88);
}

SeaCase Sea16(const SeaStructure& st) {
  waves::RealisationOptions ro;
  ro.components = 16;
  Case c = ChapterCases(ro, 1)[0];
  c.structure = st;
  c.scales = {1.0, 4.0};
  return MakeSeaCase(Model6kt(), c);
}

TEST(SeaStructure, SuctionAtCommandIsConstant) {
  SeaStructure st;
  st.suction_depth = SuctionDepth::kAtCommand;
  const SeaCase sea = Sea16(st);
  Protocol p;
  const BuiltScheme b = BuildScheme(Model6kt(), sea, PrintedInitialDesign(Scheme::kSmcBasic), p);
  ASSERT_TRUE(b.ok()) << b.message;
  const auto* src = dynamic_cast<const TrimWaveDisturbance*>(b.problem.disturbance.get());
  ASSERT_NE(src, nullptr);
  EXPECT_EQ(src->SteadyAccelerations(40.0, 0.1), src->SteadyAccelerations(55.0, 0.0));
  const SeaCase base = Sea16(SeaStructure{});
  const BuiltScheme bb = BuildScheme(Model6kt(), base, PrintedInitialDesign(Scheme::kSmcBasic), p);
  const auto* bs = dynamic_cast<const TrimWaveDisturbance*>(bb.problem.disturbance.get());
  EXPECT_EQ(bs->SteadyAccelerations(55.0, 0.0), src->SteadyAccelerations(55.0, 0.0));
  EXPECT_NE(bs->SteadyAccelerations(40.0, 0.0), src->SteadyAccelerations(40.0, 0.0));
}

TEST(SeaStructure, OptionsReachTheProblem) {
  SeaStructure st;
  st.feedforward_input = FeedforwardInput::kSteady;
  st.law_measures = LawMeasures::kWaterRelative;
  st.control_hold_s = 0.1;
  st.plane_rate_limit_deg_s = 5.0;
  const BuiltScheme b = BuildScheme(Model6kt(), Sea16(st), PrintedInitialDesign(Scheme::kSmcFeedforward), Protocol{});
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_NE(b.problem.feedforward.input, nullptr);
  EXPECT_NE(b.problem.water_motion, nullptr);
  EXPECT_EQ(b.problem.control_hold_s, 0.1);
  EXPECT_NEAR(b.problem.plane_rate_limit_rad_s, 5.0 * M_PI / 180.0, 1e-15);
  const BuiltScheme d = BuildScheme(Model6kt(), Sea16(SeaStructure{}), PrintedInitialDesign(Scheme::kSmcFeedforward), Protocol{});
  EXPECT_EQ(d.problem.feedforward.input, nullptr);
  EXPECT_EQ(d.problem.water_motion, nullptr);
  EXPECT_EQ(d.problem.control_hold_s, 0.0);
}

SeaCell Rms(const std::string& item, double factor, bool fitted, bool failed = false) {
  SeaCell c;
  c.item = item;
  c.quantity = "rms_ft";
  c.factor = factor;
  c.fitted = fitted;
  c.failed = failed;
  c.inside_spread = factor < 1.5;
  return c;
}

TEST(SeaStudyRanking, GeometricMeanOfHeldOutCellsWithFailedRunsAtTen) {
  const std::vector<SeaCell> cells = {Rms("table15", 9.0, true), Rms("table16", 2.0, false),
                                      Rms("table17", 8.0, false), Rms("table17", 1.0, false, true)};
  EXPECT_NEAR(RankingFactor(cells, {"table16", "table17"}), std::cbrt(2.0 * 8.0 * kFailedRunFactor), 1e-12);
  EXPECT_NEAR(RankingFactor(cells, {"table16"}), 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(RankingFactor(cells, {"figure35"})));
  const SeaGroup g = GroupOf(cells, [](const SeaCell& c) { return !c.fitted; });
  EXPECT_EQ(g.cells, 3);
  EXPECT_EQ(g.failed, 1);
  EXPECT_NEAR(g.geomean_factor, 4.0, 1e-12);  // over the runs that ran
  EXPECT_EQ(g.worst, 2);
  EXPECT_EQ(g.misses, 2);
}

}  // namespace sea_study
}  // namespace smc::periscope
