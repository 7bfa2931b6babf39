#pragma once
// The shard files of `smc_repro replicates` (runner/replicate_shard_job.h): a header line
// {"replicate_searches_file": 1, "shard", "shards", "tasks"} and one line per replicate search
// {"table", "case", "protocol", "replicate", "key", "search"} (the ReplicateSearch in full;
// doubles round-trip exactly, NaN as null). Everything read back is validated: a record that
// its search cannot have produced, a search of no task, a task twice or a task missing is an
// InputError naming the file, the line and what was expected. Only regular files are read.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/periscope/replicates.h"

namespace smc::ensemble {

inline constexpr const char* kReplicateShardFileTag = "{\"replicate_searches_file\":1";

// "15 ss3_head redraw 7": how a search is named in messages and matched in the merge.
std::string ReplicateTaskName(int table, const std::string& case_name,
                              periscope::SeaPerEvaluation protocol, int replicate);

// "i/n" with 0 <= i < n <= 4096; InputError (--shard) otherwise.
void ParseShardText(const std::string& text, int* shard, int* shards);

// A search's record as JSON and back (std::invalid_argument or a json exception when a field
// is missing, of the wrong type, or a count out of range).
nlohmann::json ReplicateSearchJson(const periscope::ReplicateSearch& r);
periscope::ReplicateSearch ReplicateSearchFromJson(const nlohmann::json& j);

// The lines of a shard file (without their newlines).
std::string ReplicateShardHeader(int shard, int shards, std::size_t tasks);
std::string ReplicateShardLine(int table, const std::string& case_name,
                               periscope::SeaPerEvaluation protocol, int replicate,
                               const std::string& key, const periscope::ReplicateSearch& r);

// A search the shard files must hold: its name, and what bounds a record of it.
struct ReplicateRecordSpec {
  std::string name;  // ReplicateTaskName(...)
  periscope::SeaPerEvaluation protocol = periscope::SeaPerEvaluation::kFixed;
  int replicate = 0;
  std::size_t variables = 0;  // design variables of the case's scheme
  int max_evaluations = 0;    // the search's bound
};

// "" when `r` is a record the search `spec` can have produced, else what was expected.
std::string InvalidReplicateSearch(const periscope::ReplicateSearch& r, const ReplicateRecordSpec& spec);

// The saved searches of shard files, keyed by their "key", after checking that they hold every
// search of `expected` exactly once and that every record is valid (above).
std::map<std::string, periscope::ReplicateSearch> ReadReplicateShardFiles(
    const std::vector<std::string>& files, const std::vector<ReplicateRecordSpec>& expected);

}  // namespace smc::ensemble
