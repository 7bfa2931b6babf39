// The shard files of `smc_repro replicates` (pipeline/ensemble/replicate_shard_file.h): a
// search's record round-trips exactly (NaN as null), records a search cannot have produced are
// refused, and the files must hold every expected search exactly once.
#include "pipeline/ensemble/replicate_shard_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "pipeline/common/input_error.h"
#include "tests/support/scratch_dir.h"

namespace smc::ensemble {
namespace {

using periscope::ReplicateSearch;
using periscope::SeaPerEvaluation;

ReplicateSearch Search(int replicate) {
  ReplicateSearch r;
  r.protocol = SeaPerEvaluation::kRedraw;
  r.replicate = replicate;
  r.stream_seed = 18446744073709551557ull;
  r.ok = true;
  r.first_draw_rms_ft = 0.1 + 1e-17;
  r.best_seen_rms_ft = 0.07;
  r.ratio = std::numeric_limits<double>::quiet_NaN();
  r.scaled_distance = 1.0 / 3.0;
  r.evaluations = 40;
  r.best_seen_index = 12;
  r.best_seen_seed = 7;
  r.best_seen_x = {0.5, 2.0 / 3.0};
  r.status = "MAXEVAL_REACHED";
  return r;
}

ReplicateRecordSpec Spec(int replicate) {
  return {ReplicateTaskName(15, "ss3_head", SeaPerEvaluation::kRedraw, replicate), SeaPerEvaluation::kRedraw,
          replicate, 2, 50};
}

TEST(ReplicateShardFile, ASearchRoundTripsExactly) {
  const ReplicateSearch r = Search(3);
  const ReplicateSearch back = ReplicateSearchFromJson(nlohmann::json::parse(ReplicateSearchJson(r).dump()));
  EXPECT_EQ(back.stream_seed, r.stream_seed);
  EXPECT_EQ(back.first_draw_rms_ft, r.first_draw_rms_ft);
  EXPECT_TRUE(std::isnan(back.ratio));
  EXPECT_EQ(back.scaled_distance, r.scaled_distance);
  EXPECT_EQ(back.best_seen_x, r.best_seen_x);
  EXPECT_EQ(back.status, r.status);
  nlohmann::json bad = ReplicateSearchJson(r);
  bad["evaluations"] = 4.5;
  EXPECT_THROW(ReplicateSearchFromJson(bad), std::invalid_argument);
}

TEST(ReplicateShardFile, RecordsASearchCannotProduceAreRefused) {
  EXPECT_EQ(InvalidReplicateSearch(Search(3), Spec(3)), "");
  EXPECT_NE(InvalidReplicateSearch(Search(3), Spec(4)), "");  // another replicate
  ReplicateSearch r = Search(3);
  r.evaluations = 51;  // past max_evaluations 50
  EXPECT_NE(InvalidReplicateSearch(r, Spec(3)).find("max_evaluations 50"), std::string::npos);
  r = Search(3);
  r.best_seen_x.push_back(1.0);  // three variables for a two-variable scheme
  EXPECT_NE(InvalidReplicateSearch(r, Spec(3)).find("of 2 design variables"), std::string::npos);
}

TEST(ReplicateShardFile, FilesHoldEveryExpectedSearchOnce) {
  const test_support::ScratchDir dir("replicate_shard_file");
  const std::string f = (dir / "shard.jsonl").string();
  {
    std::ofstream out(f);
    out << ReplicateShardHeader(0, 1, 2) << "\n";
    for (int r : {1, 2})
      out << ReplicateShardLine(15, "ss3_head", SeaPerEvaluation::kRedraw, r, "key" + std::to_string(r), Search(r)) << "\n";
  }
  const auto saved = ReadReplicateShardFiles({f}, {Spec(1), Spec(2)});
  ASSERT_EQ(saved.size(), 2u);
  EXPECT_EQ(saved.at("key2").replicate, 2);
  EXPECT_THROW(ReadReplicateShardFiles({f, f}, {Spec(1), Spec(2)}), InputError);           // twice
  EXPECT_THROW(ReadReplicateShardFiles({f}, {Spec(1), Spec(2), Spec(3)}), InputError);     // tasks 3
  EXPECT_THROW(ReadReplicateShardFiles({f}, {Spec(1)}), InputError);                       // tasks 1
}

TEST(ReplicateShardFile, AShardIsIOfNWithIBelowN) {
  int i = -1, n = -1;
  ParseShardText("3/8", &i, &n);
  EXPECT_EQ(i, 3);
  EXPECT_EQ(n, 8);
  for (const char* bad : {"8/8", "-1/2", "1/0", "a/b", "1/", "/2", "1/2x", "0/4097"})
    EXPECT_THROW(ParseShardText(bad, &i, &n), InputError) << bad;
}

}  // namespace
}  // namespace smc::ensemble
