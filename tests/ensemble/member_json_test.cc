// Non-finite numbers through a member's JSON line, a members file (shard) and a merge: the
// encoding of report::JsonNumber ("inf", "-inf", NaN as null; docs/report_diff.md), so that
// a report merged from shards has the numbers of one computed in one process.
#include "pipeline/ensemble/member_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "pipeline/ensemble/shards.h"
#include "tests/support/model_fixture.h"
#include "tests/support/scratch_dir.h"

namespace smc::ensemble {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using test_support::kNaN;

MemberResult Member(std::uint64_t index) {
  Record r;
  r.metrics.status = MemberStatus::kOk;
  r.metrics.time_to_reach_s = kInf;  // any field may hold an infinity
  r.metrics.min_depth_ft = -kInf;
  r.metrics.overshoot_ft = kNaN;  // no value
  r.metrics.rms_about_command_ft = 0.1 + static_cast<double>(index);
  r.eta_crit = kInf;
  r.rhs_evaluations = 7;
  MemberResult m;
  m.member = index;
  m.factors.push_back(MemberFactors{});
  m.records.push_back({r});
  return m;
}

void ExpectNonFiniteKept(const MemberResult& m, std::uint64_t index) {
  ASSERT_EQ(m.member, index);
  ASSERT_EQ(m.records.size(), 1u);
  ASSERT_EQ(m.records[0].size(), 1u);
  const Record& r = m.records[0][0];
  EXPECT_EQ(r.metrics.time_to_reach_s, kInf);
  EXPECT_EQ(r.metrics.min_depth_ft, -kInf);
  EXPECT_TRUE(std::isnan(r.metrics.overshoot_ft));
  EXPECT_EQ(r.eta_crit, kInf);
  EXPECT_EQ(r.metrics.rms_about_command_ft, 0.1 + static_cast<double>(index));
}

TEST(MemberJson, WritesInfinitiesAsStringsAndNaNAsNull) {
  const nlohmann::json j = ToJson(Member(0));
  const nlohmann::json& r = j.at("cases").at(0).at("designs").at(0);
  EXPECT_EQ(r.at("time_to_reach_s"), "inf");
  EXPECT_EQ(r.at("min_depth_ft"), "-inf");
  EXPECT_TRUE(r.at("overshoot_ft").is_null());
  EXPECT_EQ(r.at("eta_crit"), "inf");
  ExpectNonFiniteKept(MemberFromJson(j), 0);
}

TEST(MemberJson, StatusesRoundTripAndAnUnknownOneIsRefused) {
  for (const std::string text : {"ok", "diverged", "too_few_samples", "empty_window", "left_envelope",
                                 "step size collapse", "design_failed: S^T B singular"}) {
    nlohmann::json j = ToJson(Member(0));
    j["cases"][0]["designs"][0]["status"] = text;
    const MemberMetrics m = MemberFromJson(j).records[0][0].metrics;
    EXPECT_EQ(m.StatusText(), text);
    EXPECT_EQ(m.ok(), text == "ok");
  }
  MemberMetrics collapse;
  collapse.SetStatusText("step size collapse");
  EXPECT_EQ(collapse.status, MemberStatus::kRunFailed);
  EXPECT_EQ(collapse.message, "step size collapse");
  MemberMetrics design;
  design.SetStatusText("design_failed: S^T B singular");
  EXPECT_EQ(design.status, MemberStatus::kDesignFailed);
  EXPECT_EQ(design.message, "S^T B singular");
  nlohmann::json j = ToJson(Member(0));
  j["cases"][0]["designs"][0]["status"] = "fine";
  EXPECT_THROW(MemberFromJson(j), std::invalid_argument);
}

TEST(MemberJson, RefusesAStringThatIsNotAnInfinity) {
  nlohmann::json j = ToJson(Member(0));
  j["cases"][0]["designs"][0]["overshoot_ft"] = "nan";
  try {
    MemberFromJson(j);
    FAIL() << "a string other than inf / -inf was read as a number";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "member record: 'overshoot_ft' is not a number");
  }
}

TEST(MemberJson, NonFiniteNumbersSurviveShardsAndMerge) {
  namespace fs = std::filesystem;
  const fs::path dir = test_support::TempPath("member_json_test_shards");
  fs::remove_all(dir);
  MembersFileHeader h;
  h.scenario = "inf_round_trip";
  h.fingerprint = Fingerprint("inf_round_trip");
  h.seed = 3;
  h.members = 2;
  h.shards = 2;
  h.cases = 1;
  h.designs = 1;
  std::vector<MembersFile> files;
  std::vector<std::string> paths;
  for (std::uint64_t shard = 0; shard < 2; ++shard) {
    h.shard = shard;
    const std::string path = (dir / ("shard" + std::to_string(shard) + ".jsonl")).string();
    std::vector<MemberResult> done;
    {
      MembersWriter w(path, h, false, &done);
      w.Append(Member(shard));
      w.Close();
    }
    EXPECT_TRUE(done.empty());
    files.push_back(ReadMembersFile(path));
    paths.push_back(path);
    ASSERT_EQ(files.back().members.size(), 1u);
    EXPECT_FALSE(files.back().torn_last_line);
  }
  h.shard = 0;
  h.shards = 1;
  const std::vector<MemberResult> merged = MergeMembers(paths, files, h);
  ASSERT_EQ(merged.size(), 2u);
  for (std::uint64_t i = 0; i < 2; ++i) {
    ExpectNonFiniteKept(merged[i], i);
    EXPECT_EQ(ToJson(merged[i]).dump(), ToJson(Member(i)).dump());
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smc::ensemble
