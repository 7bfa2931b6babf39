// The Session's entries in the result store (periscope/session_entries.h, session_codec.h,
// periscope/session_store.h): the codec gives every number back bit for bit and its own text
// byte for byte; a stored calibration or optimum is taken back by another Session and equals a
// recomputed one; a corrupted or truncated entry is recomputed (and replaced); another value of
// any key field is another entry.
#include "pipeline/periscope/session_entries.h"

#include <gtest/gtest.h>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "pipeline/periscope/session.h"
#include "pipeline/periscope/session_codec.h"
#include "tests/support/calibration_landscape.h"
#include "tests/support/counting_store.h"
#include "tests/support/periscope_fixtures.h"
#include "tests/support/scratch_dir.h"

// A namespace of its own: periscope_test compiles its sources in unity batches.
namespace smc::periscope::session_entries_test {
namespace {
namespace fs = std::filesystem;
using test_support::CheapSea;
using test_support::CheapSetup;
using test_support::Model6kt;

// Five simulations: a 2 x 2 grid and the start, no refinement.
CalibrationOptions TinyGrid() {
  CalibrationOptions o;
  o.a_points = 2;
  o.b_points = 2;
  o.refine_starts = 0;
  return o;
}
const CalibrationTarget kTarget{54.9, 0.6};

Design Initial() {
  Design d = EmptyDesign(Scheme::kSmcBasic);
  d.S_lower << -0.2, 0.1, 0.02, -0.03;
  d.eta = {0.05, 0.05};
  d.trim = {2.0, 1.0};
  return d;
}

// `r` without its CPU time (provenance: two computations differ there and nowhere else).
std::string WithoutCpu(CalibrationResult r) {
  r.cpu_s = 0.0;
  return EncodeCalibration(r);
}

TEST(SessionCodec, EveryDoubleComesBackBitForBitAndTheTextByteForByte) {
  CalibrationResult r = CalibrateWith(test_support::SmoothLandscape, kTarget, TinyGrid());
  r.design = Initial();
  const double odd[] = {0.1, 1.0 / 3.0, -0.0, 5e-324, std::numeric_limits<double>::max(),
                        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                        2.2250738585072014e-308, 123456789.12345678};
  for (const double v : odd) {
    r.mismatch = v;
    r.scales.suction = -v;
    std::string why;
    const std::optional<CalibrationResult> back = DecodeCalibration(EncodeCalibration(r), &why);
    ASSERT_TRUE(back) << why;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back->mismatch), std::bit_cast<std::uint64_t>(v)) << v;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back->scales.suction), std::bit_cast<std::uint64_t>(-v)) << v;
    EXPECT_EQ(EncodeCalibration(*back), EncodeCalibration(r));
  }
  r.achieved_rms_about_mean_ft = std::nan("");
  const std::optional<CalibrationResult> back = DecodeCalibration(EncodeCalibration(r), nullptr);
  ASSERT_TRUE(back);
  EXPECT_TRUE(std::isnan(back->achieved_rms_about_mean_ft));
  EXPECT_EQ(back->path.size(), r.path.size());
  EXPECT_EQ(back->design.S_lower, r.design.S_lower);
}

TEST(SessionCodec, AJointCalibrationsFitsComeBackEachTarget) {
  CalibrationResult r = CalibrateWith(test_support::SmoothLandscape, kTarget, TinyGrid());
  r.joint = {{15, 51.5, 1.48, 53.1, 0.19, "ok"}, {17, 55.0, 0.467, std::nan(""), std::nan(""), "diverged"}};
  std::string why;
  const std::optional<CalibrationResult> back = DecodeCalibration(EncodeCalibration(r), &why);
  ASSERT_TRUE(back) << why;
  ASSERT_EQ(back->joint.size(), 2u);
  EXPECT_EQ(back->joint[1].table, 17);
  EXPECT_EQ(back->joint[0].achieved_rms_ft, 0.19);
  EXPECT_TRUE(std::isnan(back->joint[1].achieved_mean_depth_ft));
  EXPECT_EQ(back->joint[1].status, "diverged");
  EXPECT_EQ(EncodeCalibration(*back), EncodeCalibration(r));
}

TEST(SessionCodec, SharedCalibrationsAndOptimaRoundTripByteForByte) {
  const SharedCalibrationResult shared = CalibrateSharedWith(
      {test_support::SmoothLandscape, test_support::SmoothLandscape}, {kTarget, {55.1, 0.7}}, {"a", "b"}, TinyGrid());
  std::string why;
  const std::optional<SharedCalibrationResult> s = DecodeSharedCalibration(EncodeSharedCalibration(shared), &why);
  ASSERT_TRUE(s) << why;
  EXPECT_EQ(EncodeSharedCalibration(*s), EncodeSharedCalibration(shared));
  ASSERT_EQ(s->cases.size(), 2u);

  const OptimisedDesign opt = OptimiseDesign(Model6kt(), CheapSea(0), Initial(), CheapSetup(3, 1e-4));
  ASSERT_FALSE(opt.trace.empty());
  const std::optional<OptimisedDesign> o = DecodeOptimisedDesign(EncodeOptimisedDesign(opt), &why);
  ASSERT_TRUE(o) << why;
  EXPECT_EQ(EncodeOptimisedDesign(*o), EncodeOptimisedDesign(opt));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(o->optimised_metrics.rms_error_ft),
            std::bit_cast<std::uint64_t>(opt.optimised_metrics.rms_error_ft));
  EXPECT_EQ(o->optimised_report.K, opt.optimised_report.K);
}

TEST(SessionCodec, ABadValueIsRefusedWithTheFieldNamed) {
  const std::string good = EncodeCalibration(CalibrateWith(test_support::SmoothLandscape, kTarget, TinyGrid()));
  std::string why;
  EXPECT_FALSE(DecodeCalibration(good.substr(0, good.size() / 2), &why));  // truncated
  EXPECT_NE(why.find("not JSON"), std::string::npos) << why;
  std::string retyped = good;
  retyped.replace(retyped.find("\"evaluations\":"), 14, "\"evaluations\":1.5,\"x\":");
  EXPECT_FALSE(DecodeCalibration(retyped, &why));
  EXPECT_NE(why.find("evaluations"), std::string::npos) << why;
  EXPECT_FALSE(DecodeCalibration("{}", &why));
  EXPECT_FALSE(DecodeOptimisedDesign(good, &why));  // a calibration is not an optimum
}

// `text` (an encoded entry) with its status set to `status`.
std::string WithStatus(const std::string& text, int status) {
  nlohmann::json j = nlohmann::json::parse(text);
  j["status"] = status;
  return j.dump();
}

TEST(SessionCodec, EveryCalibrationStatusDecodesAndNoOtherValue) {
  const CalibrationResult cal = CalibrateWith(test_support::SmoothLandscape, kTarget, TinyGrid());
  const std::string good = EncodeCalibration(cal);
  const int last = int(CalibrationStatus::kLast);
  for (int v = 0; v <= last; ++v) {
    const std::optional<CalibrationResult> back = DecodeCalibration(WithStatus(good, v), nullptr);
    ASSERT_TRUE(back) << v;
    EXPECT_EQ(int(back->status), v);
  }
  std::string why;
  EXPECT_FALSE(DecodeCalibration(WithStatus(good, last + 1), &why));
  EXPECT_NE(why.find("status is not a known value"), std::string::npos) << why;
  EXPECT_FALSE(DecodeCalibration(WithStatus(good, -1), &why));
  // A shared calibration holds any status but kUncalibrated (mode none fits nothing).
  const std::string shared = EncodeSharedCalibration(CalibrateSharedWith(
      {test_support::SmoothLandscape}, {kTarget}, {"a"}, TinyGrid()));
  for (int v = 0; v <= last; ++v) {
    const std::optional<SharedCalibrationResult> back = DecodeSharedCalibration(WithStatus(shared, v), nullptr);
    EXPECT_EQ(back.has_value(), v != int(CalibrationStatus::kUncalibrated)) << v;
    if (back) {
      EXPECT_EQ(int(back->status), v);
    }
  }
}

struct Stored {
  test_support::ScratchDir dir;
  SessionEntries entries;
  explicit Stored(const std::string& name)
      : dir("session_entries_" + name), entries(store::Store::Open(dir.path().string())) {}
};

Protocol Short() { return CheapSetup(3, 1e-4).search; }

TEST(SessionEntries, AStoredCalibrationAndOptimumAreTakenBackAndEqualRecomputedOnes) {
  Stored st("taken_back");
  const SeaCase sea = CheapSea(0);
  std::string first_cal, first_opt;
  {
    Session a;
    a.UseStore(&st.entries);
    first_cal = WithoutCpu(a.Calibration(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid()));
    first_opt = EncodeOptimisedDesign(a.Optimisation(Model6kt(), sea, Initial(), CheapSetup(3, 1e-4)));
  }
  Session b;  // another process in effect: nothing in memory
  const test_support::CountingStore counting(st.entries);
  b.UseStore(&counting);
  EXPECT_EQ(WithoutCpu(b.Calibration(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid())), first_cal);
  EXPECT_EQ(EncodeOptimisedDesign(b.Optimisation(Model6kt(), sea, Initial(), CheapSetup(3, 1e-4))), first_opt);
  EXPECT_EQ(counting.found(), 2);
  Session c;  // no store: recomputed
  EXPECT_EQ(WithoutCpu(c.Calibration(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid())), first_cal);
  EXPECT_EQ(EncodeOptimisedDesign(c.Optimisation(Model6kt(), sea, Initial(), CheapSetup(3, 1e-4))), first_opt);
}

TEST(SessionEntries, TheSessionReturnsWhatTheStoreHolds) {
  Stored st("planted");
  const SeaCase sea = CheapSea(0);
  CalibrationResult planted = CalibrateWith(test_support::SmoothLandscape, kTarget, TinyGrid());
  planted.scales = {7.25, 0.125};
  st.entries.Keep("calibration " + CalibrationKey(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid()), planted);
  Session s;
  s.UseStore(&st.entries);
  const CalibrationResult& got = s.Calibration(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid());
  EXPECT_EQ(got.scales.first_order, 7.25);  // taken, not computed
  // The same key under another kind (uncalibrated) is another entry.
  EXPECT_EQ(s.Uncalibrated(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid()).scales.first_order, 1.0);
}

TEST(SessionEntries, AnUncalibratedSeaIsNeitherConvergedNorFailed) {
  Session s;
  const CalibrationResult& u = s.Uncalibrated(Model6kt(), CheapSea(0), Initial(), Short(), kTarget, TinyGrid());
  EXPECT_EQ(u.status, CalibrationStatus::kUncalibrated);
  EXPECT_FALSE(u.ok());
  EXPECT_FALSE(u.failed());
  EXPECT_EQ(u.BriefReport().rfind("uncalibrated; ", 0), 0u) << u.BriefReport();
  EXPECT_STREQ(ToString(u.status), "uncalibrated");
}

TEST(SessionEntries, ACorruptedOrTruncatedEntryIsRecomputedAndReplaced) {
  Stored st("corrupted");
  const SeaCase sea = CheapSea(0);
  const std::string key = "calibration " + CalibrationKey(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid());
  Session fresh;
  const std::string recomputed = WithoutCpu(fresh.Calibration(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid()));
  const std::string store_key = SessionEntries::StoreKey(key);
  const fs::path file = st.dir.path() / "entries" / store_key.substr(0, 2) / store_key;
  for (int damage = 0; damage < 3; ++damage) {
    if (damage == 2) {
      st.entries.Put(key, "{\"status\":0}");  // an entry whose value does not decode
    } else {
      Session s;
      s.UseStore(&st.entries);
      s.Calibration(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid());
      ASSERT_TRUE(fs::exists(file));
      const std::string bytes = [&] { std::ifstream in(file, std::ios::binary); return std::string(std::istreambuf_iterator<char>(in), {}); }();
      std::ofstream out(file, std::ios::binary | std::ios::trunc);
      out << (damage == 0 ? bytes.substr(0, bytes.size() / 2) : bytes + "x");  // torn, or grown
    }
    CalibrationResult probe;
    EXPECT_FALSE(st.entries.Find(key, &probe)) << damage;
    Session s;
    s.UseStore(&st.entries);
    EXPECT_EQ(WithoutCpu(s.Calibration(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid())), recomputed);
    EXPECT_TRUE(st.entries.Find(key, &probe)) << damage;  // replaced by the recomputed one
  }
}

TEST(SessionEntries, AnotherValueOfAnyKeyFieldMisses) {
  Stored st("key_fields");
  const SeaCase sea = CheapSea(0);
  const CalibrationResult value = CalibrateWith(test_support::SmoothLandscape, kTarget, TinyGrid());
  st.entries.Keep("calibration " + CalibrationKey(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid()), value);
  CalibrationResult out;
  ASSERT_TRUE(st.entries.Find("calibration " + CalibrationKey(Model6kt(), sea, Initial(), Short(), kTarget, TinyGrid()), &out));
  SuboffModel model = Model6kt();
  model.A(1, 1) *= 1.0 + 1e-12;
  SeaCase reseeded = sea;
  reseeded.spec.realisation.seed += 1;
  Design design = Initial();
  design.eta[1] += 1e-9;
  Protocol protocol = Short();
  protocol.rtol *= 0.5;
  CalibrationTarget target = kTarget;
  target.rms_about_mean_ft += 0.001;
  CalibrationOptions options = TinyGrid();
  options.b_max = 31.0;
  const std::string changed[] = {
      CalibrationKey(model, sea, Initial(), Short(), kTarget, TinyGrid()),
      CalibrationKey(Model6kt(), reseeded, Initial(), Short(), kTarget, TinyGrid()),
      CalibrationKey(Model6kt(), sea, design, Short(), kTarget, TinyGrid()),
      CalibrationKey(Model6kt(), sea, Initial(), protocol, kTarget, TinyGrid()),
      CalibrationKey(Model6kt(), sea, Initial(), Short(), target, TinyGrid()),
      CalibrationKey(Model6kt(), sea, Initial(), Short(), kTarget, options)};
  for (const std::string& k : changed) EXPECT_FALSE(st.entries.Find("calibration " + k, &out));
  OptimisedDesign opt;
  EXPECT_FALSE(st.entries.Find("optimum " + ModelKey(Model6kt()) + "; " +
                                   OptimisationKey(sea, Initial(), CheapSetup(3, 1e-4)), &opt));
}

}  // namespace
}  // namespace smc::periscope::session_entries_test
