// Calibration modes (docs/periscope_depth.md): one pair of scales shared by every case, or none.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/periscope/calibration.h"
#include "tests/support/calibration_landscape.h"

namespace smc::periscope {
namespace {

// Closed-form landscapes standing in for two cases' simulations (calibration_landscape.h).
CalibrationIterate CaseA(const WaveScales& s) { return test_support::SmoothLandscape(s); }
CalibrationIterate CaseB(const WaveScales& s) {  // a rougher sea: twice the RMS per unit a
  CalibrationIterate p = CaseA(s);
  p.mean_depth_ft -= 0.5;
  p.rms_about_mean_ft = 0.6 * s.first_order + 0.004 * s.suction;
  return p;
}

CalibrationTarget At(CalibrationIterate (*f)(const WaveScales&), WaveScales s) {
  return {f(s).mean_depth_ft, f(s).rms_about_mean_ft};
}

TEST(SharedCalibration, OnePairMeetsEveryCaseWhenTheCasesAgree) {
  const WaveScales truth{3.3, 7.5};
  const SharedCalibrationResult r = CalibrateSharedWith({CaseA, CaseB}, {At(CaseA, truth), At(CaseB, truth)},
                                                        {"a", "b"});
  ASSERT_EQ(r.cases.size(), 2u);
  EXPECT_NEAR(r.scales.first_order, 3.3, 0.05);
  EXPECT_NEAR(r.scales.suction, 7.5, 1.0);
  for (const CalibrationResult& c : r.cases) {
    EXPECT_EQ(c.scales.first_order, r.scales.first_order);  // the same pair in every case
    EXPECT_EQ(c.scales.suction, r.scales.suction);
  }
  EXPECT_EQ(r.cases[1].case_name, "b");
  EXPECT_NEAR(r.cases[1].achieved_rms_about_mean_ft, CaseB(r.scales).rms_about_mean_ft, 1e-12);
  EXPECT_NE(r.message.find("Shared calibration"), std::string::npos);
}

TEST(SharedCalibration, CasesThatNeedDifferentScalesAreNotAllMet) {
  // Per case, A wants a = 3.3 and B wants a = 1.65 for the same RMS: no one pair meets both.
  const CalibrationTarget t = At(CaseA, {3.3, 7.5});
  CalibrationTarget tb = t;
  tb.mean_depth_ft -= 0.5;
  const CalibrationResult alone_a = CalibrateWith(CaseA, t);
  const CalibrationResult alone_b = CalibrateWith(CaseB, tb);
  ASSERT_TRUE(alone_a.ok());
  ASSERT_TRUE(alone_b.ok());
  EXPECT_GT(alone_a.scales.first_order / alone_b.scales.first_order, 1.5);
  const SharedCalibrationResult r = CalibrateSharedWith({CaseA, CaseB}, {t, tb}, {"a", "b"});
  EXPECT_EQ(r.status, CalibrationStatus::kTargetsNotMet);
  EXPECT_FALSE(r.cases[0].ok() && r.cases[1].ok());
  for (const CalibrationResult& c : r.cases) EXPECT_NE(c.status, CalibrationStatus::kEverySimulationFailed);
  // The shared pair lies between the two per-case pairs, and its summed mismatch is no worse than
  // either per-case pair's summed mismatch.
  EXPECT_GT(r.scales.first_order, alone_b.scales.first_order);
  EXPECT_LT(r.scales.first_order, alone_a.scales.first_order);
  auto total = [&](const WaveScales& s) {
    const auto a = CaseA(s), b = CaseB(s);
    const CalibrationOptions o;
    auto j = [&](const CalibrationIterate& p, const CalibrationTarget& q) {
      const double em = (p.mean_depth_ft - q.mean_depth_ft) / o.mean_tolerance_ft;
      const double er = (p.rms_about_mean_ft - q.rms_about_mean_ft) / o.rms_tolerance_ft;
      return em * em + er * er;
    };
    return j(a, t) + j(b, tb);
  };
  EXPECT_NEAR(r.mismatch, total(r.scales), 1e-6 * r.mismatch);
  EXPECT_LE(r.mismatch, total(alone_a.scales));
  EXPECT_LE(r.mismatch, total(alone_b.scales));
}

TEST(SharedCalibration, BadInputThrows) {
  EXPECT_THROW(CalibrateSharedWith({CaseA}, {}, {"a"}), std::invalid_argument);
  EXPECT_THROW(CalibrateSharedWith({}, {}, {}), std::invalid_argument);
}

TEST(CalibrationMode, Names) {
  EXPECT_STREQ(ToString(CalibrationMode::kPerCase), "per_case");
  EXPECT_STREQ(ToString(CalibrationMode::kShared), "shared");
  EXPECT_STREQ(ToString(CalibrationMode::kNone), "none");
}

}  // namespace
}  // namespace smc::periscope
