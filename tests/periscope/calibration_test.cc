#include "tests/periscope/printed_designs.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/session.h"

#include <gtest/gtest.h>

#include <cmath>

#include "models/model_loader.h"
#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/periscope_spec.h"
#include "tests/support/calibration_landscape.h"

namespace smc::periscope {
namespace {

// A smooth closed-form landscape standing in for the simulation (calibration_landscape.h).
constexpr auto Smooth = &test_support::SmoothLandscape;

TEST(Calibration, MeetsReachableTargetsOnASmoothLandscape) {
  const CalibrationTarget t{Smooth({3.3, 7.5}).mean_depth_ft, Smooth({3.3, 7.5}).rms_about_mean_ft};
  const CalibrationResult c = CalibrateWith(Smooth, t);
  ASSERT_TRUE(c.ok()) << c.message;
  EXPECT_EQ(c.status, CalibrationStatus::kTargetsMet);
  EXPECT_EQ(c.BriefReport().rfind("converged; Converged: a = ", 0), 0u) << c.BriefReport();
  EXPECT_LE(std::abs(c.achieved_mean_depth_ft - t.mean_depth_ft), c.options.mean_tolerance_ft);
  EXPECT_LE(std::abs(c.achieved_rms_about_mean_ft - t.rms_about_mean_ft), c.options.rms_tolerance_ft);
  EXPECT_NEAR(c.scales.first_order, 3.3, 0.05);
  EXPECT_NEAR(c.scales.suction, 7.5, 0.5);
  EXPECT_EQ(c.evaluations, static_cast<int>(c.path.size()));
  EXPECT_LE(c.evaluations, 10 * 4 + 1 + 2 * 15);
  EXPECT_NE(c.message.find("Converged"), std::string::npos);
}

TEST(Calibration, TargetsNeedingNegativeSuctionAreReportedNotHidden) {
  // Here suction deepens the mean: mean 53 with RMS 1.0 (a = 5) needs b = -10.
  auto f = [](const WaveScales& s) {
    CalibrationIterate p;
    p.status = "ok";
    p.mean_depth_ft = 55.0 - 0.2 * s.first_order + 0.1 * s.suction;
    p.rms_about_mean_ft = 0.2 * s.first_order;
    return p;
  };
  const CalibrationResult c = CalibrateWith(f, {53.0, 1.0});
  EXPECT_EQ(c.status, CalibrationStatus::kTargetsNotMet);
  EXPECT_EQ(c.BriefReport().rfind("NOT converged; Not converged: at the best point", 0), 0u)
      << c.BriefReport();
  EXPECT_GE(c.scales.suction, 0.0);
  EXPECT_NEAR(c.achieved_mean_depth_ft, f(c.scales).mean_depth_ft, 1e-12);
  EXPECT_NE(c.message.find("Not converged"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("bound b = 0"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("reachable alone but not together"), std::string::npos) << c.message;
}

TEST(Calibration, AMeanOutsideTheRangeNamesThatTarget) {
  auto f = [](const WaveScales& s) {
    CalibrationIterate p;
    p.status = s.first_order > 10.0 ? "left_envelope: broached" : "ok";
    p.mean_depth_ft = 54.0 - 0.01 * s.first_order - 0.1 * s.suction;
    p.rms_about_mean_ft = 0.3 * s.first_order;
    return p;
  };
  const CalibrationResult c = CalibrateWith(f, {55.0, 1.0});
  EXPECT_EQ(c.status, CalibrationStatus::kTargetsNotMet);
  EXPECT_GT(c.failed_evaluations, 0);
  EXPECT_NE(c.message.find("mean depth target 55 ft is out of reach"), std::string::npos)
      << c.message;
  EXPECT_NE(c.message.find("negative suction scale"), std::string::npos) << c.message;
}

TEST(Calibration, EverySimulationFailingIsItsOwnStatus) {
  auto f = [](const WaveScales&) {
    CalibrationIterate p;
    p.status = "left_envelope: broached";
    return p;
  };
  const CalibrationResult c = CalibrateWith(f, {55.0, 1.0});
  EXPECT_EQ(c.status, CalibrationStatus::kEverySimulationFailed);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.failed_evaluations, c.evaluations);
  EXPECT_STREQ(ToString(c.status), "every_simulation_failed");
  EXPECT_NE(c.message.find("(first: left_envelope: broached)"), std::string::npos) << c.message;
}

TEST(Calibration, InvalidOptionsThrowWithTheField) {
  CalibrationOptions o;
  o.b_points = 1;
  try {
    CalibrateWith(Smooth, {54.0, 1.0}, o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("b_points"), std::string::npos) << e.what();
  }
}

const SuboffModel& Model() {
  static const SuboffModel m = LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
  return m;
}

TEST(Calibration, SimulatedCaseIsDeterministicAndCachedOnce) {
  waves::RealisationOptions ro;
  ro.components = 16;
  const SeaCase sea = MakeSeaCase(Model(), ChapterCases(ro, 1)[0]);
  Protocol p;
  p.settle_s = 100.0;
  p.t_end_s = 200.0;
  CalibrationOptions o;
  o.a_min = 1.0;
  o.a_max = 4.0;
  o.a_points = 3;
  o.b_max = 8.0;
  o.b_points = 2;
  o.start = {2.0, 0.0};
  o.refine_starts = 1;
  o.max_iterations = 6;
  const Design d = PrintedInitialDesign(Scheme::kSmcBasic);
  const CalibrationTarget t{54.5, 0.6};
  const CalibrationResult r1 = Calibrate(Model(), sea, d, p, t, o);
  const CalibrationResult r2 = Calibrate(Model(), sea, d, p, t, o);
  ASSERT_EQ(r1.path.size(), r2.path.size());
  for (std::size_t i = 0; i < r1.path.size(); ++i) {
    EXPECT_EQ(r1.path[i].scales.first_order, r2.path[i].scales.first_order);
    EXPECT_EQ(r1.path[i].scales.suction, r2.path[i].scales.suction);
    EXPECT_EQ(r1.path[i].mean_depth_ft, r2.path[i].mean_depth_ft);
    EXPECT_EQ(r1.path[i].rms_about_mean_ft, r2.path[i].rms_about_mean_ft);
  }
  EXPECT_EQ(r1.message, r2.message);
  EXPECT_EQ(r1.case_name, "ss3_head");
  Session session;
  const CalibrationResult& c1 = session.Calibration(Model(), sea, d, p, t, o);
  const CalibrationResult& c2 = session.Calibration(Model(), sea, d, p, t, o);
  EXPECT_EQ(&c1, &c2);
  EXPECT_EQ(c1.scales.first_order, r1.scales.first_order);
  EXPECT_EQ(c1.scales.suction, r1.scales.suction);
  CalibrationTarget other = t;
  other.mean_depth_ft += 0.01;
  EXPECT_NE(CalibrationKey(Model(), sea, d, p, t, o), CalibrationKey(Model(), sea, d, p, other, o));
}

}  // namespace
}  // namespace smc::periscope

namespace smc::scenario {
namespace {

constexpr const char* kBlock = R"(calibration:
  design:
    S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]]
    eta: [0.05, 0.05]
    H_klb: 20.0
    F_klb: 0.0
  target:
    mean_depth_ft: 53.46
    rms_error_ft: 1.48
  protocol: {z_cmd_ft: 55.0, start: trimmed, settle_s: 100.0, t_end_s: 400.0, sample_dt_s: 0.5,
             rtol: 1.0e-6, max_step_s: 1.0}
  mean_tolerance_ft: 0.005
  rms_tolerance_ft: 0.005
  search: {a_points: 6, b_max: 20.0}
)";

CalibrationSpec Parse(const std::string& text) {
  const YAML::Node root = YAML::Load(text);
  YamlMap m(root["calibration"], "fig.yaml", "calibration");
  return ParseCalibration(m);
}

std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(CalibrationBlock, ParsesDesignTargetAndSearch) {
  const CalibrationSpec c = Parse(kBlock);
  EXPECT_EQ(c.design.S_lower(0, 1), 1.7281);
  EXPECT_EQ(c.design.S_lower(1, 0), 0.0170);
  EXPECT_EQ(c.design.eta(1), 0.05);
  EXPECT_EQ(c.design.trim.heavy_klb, 20.0);
  EXPECT_EQ(c.target.mean_depth_ft, 53.46);
  EXPECT_EQ(c.target.rms_about_mean_ft, 1.48);
  EXPECT_EQ(c.options.a_points, 6);
  EXPECT_EQ(c.options.b_max, 20.0);
  EXPECT_EQ(c.options.b_points, periscope::CalibrationOptions{}.b_points);
  EXPECT_EQ(c.options.Validate(), "");
}

TEST(CalibrationBlock, ErrorsNameFileKeyAndLine) {
  const std::string missing = ErrorOf(Replace(kBlock, "    rms_error_ft: 1.48\n", ""));
  EXPECT_NE(missing.find("fig.yaml"), std::string::npos) << missing;
  EXPECT_NE(missing.find("calibration.target.rms_error_ft"), std::string::npos) << missing;

  const std::string unknown = ErrorOf(Replace(kBlock, "    F_klb: 0.0\n", "    F_klb: 0.0\n    G_klb: 1\n"));
  EXPECT_NE(unknown.find("calibration.design.G_klb"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("fig.yaml:7:"), std::string::npos) << unknown;

  const std::string matrix = ErrorOf(Replace(kBlock, "[[-0.0985, 1.7281], [0.0170, -0.0985]]", "[[1, 2]]"));
  EXPECT_NE(matrix.find("calibration.design.S_lower"), std::string::npos) << matrix;
  EXPECT_NE(matrix.find("fig.yaml:3:"), std::string::npos) << matrix;

  const std::string bmax = ErrorOf(Replace(kBlock, "b_max: 20.0", "b_max: -1.0"));
  EXPECT_NE(bmax.find("calibration.search.b_max"), std::string::npos) << bmax;
  EXPECT_NE(bmax.find("fig.yaml:14:"), std::string::npos) << bmax;

  const std::string rms = ErrorOf(Replace(kBlock, "rms_error_ft: 1.48", "rms_error_ft: 0.0"));
  EXPECT_NE(rms.find("calibration.target.rms_error_ft"), std::string::npos) << rms;
}

}  // namespace
}  // namespace smc::scenario
