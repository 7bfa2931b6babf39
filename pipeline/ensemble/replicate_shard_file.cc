// The shard files of `smc_repro replicates` (replicate_shard_file.h).
#include "pipeline/ensemble/replicate_shard_file.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "pipeline/common/data_file.h"
#include "pipeline/common/input_error.h"

namespace smc::ensemble {
namespace {
namespace shard_forms {  // (a unity batch shares one anonymous namespace)

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double Number(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

// A whole number of `j[key]` within T's range (a double or an out-of-range number is refused:
// casting it would be undefined behaviour).
template <typename T>
T WholeOf(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  const bool fits = v.is_number_unsigned()   ? v.get<std::uint64_t>() <= std::uint64_t(std::numeric_limits<T>::max())
                    : v.is_number_integer() ? std::numeric_limits<T>::is_signed &&
                                                  v.get<std::int64_t>() >= std::int64_t(std::numeric_limits<T>::min()) &&
                                                  v.get<std::int64_t>() <= std::int64_t(std::numeric_limits<T>::max())
                                            : false;
  if (!fits) throw std::invalid_argument(std::string("'") + key + "' is not a whole number in range, got " + v.dump());
  return v.get<T>();
}

periscope::SeaPerEvaluation ProtocolOf(const nlohmann::json& j) {
  return j.at("protocol").get<std::string>() == "redraw" ? periscope::SeaPerEvaluation::kRedraw
                                                         : periscope::SeaPerEvaluation::kFixed;
}

// The header line of a shard file of these `tasks` searches (InputError otherwise).
void CheckHeader(const std::string& f, const nlohmann::json& j, std::size_t tasks) {
  if (!j.is_object() || !j.contains("replicate_searches_file"))
    throw InputError(f, "replicate_searches_file", 1, "the header line of a shard file of `smc_repro replicates`");
  if (!j.contains("tasks") || !j.at("tasks").is_number_unsigned() || j.at("tasks").get<std::uint64_t>() != tasks)
    throw InputError(f, "tasks", 1, "a shard of these scenarios' " + std::to_string(tasks) +
                                        " replicate searches, got " + (j.contains("tasks") ? j.at("tasks").dump() : "none"));
}

nlohmann::json ParseLine(const std::string& f, const std::string& line, int n) {
  if (JsonTooDeepAt(line, 4) != std::string::npos)
    throw InputError(f, "search", n, "a replicate record (nested deeper than one is)");
  try {
    return nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(f, "json", n, std::string("one JSON object per line (") + e.what() + ")");
  }
}

// The expected searches by name: the spec and the file each was seen in ("" not yet).
using Expected = std::map<std::string, std::pair<const ReplicateRecordSpec*, std::string>>;

// One record line `j` (line n of file f) checked and added to `saved`.
void TakeRecord(const std::string& f, int n, const nlohmann::json& j, Expected& expected,
                std::map<std::string, periscope::ReplicateSearch>& saved) {
  const int table = WholeOf<int>(j, "table");
  const std::string case_name = j.at("case").get<std::string>();
  const periscope::SeaPerEvaluation protocol = ProtocolOf(j);
  const std::string name = ReplicateTaskName(table, case_name, protocol, WholeOf<int>(j, "replicate"));
  const auto it = expected.find(name);
  if (it == expected.end())
    throw InputError(f, "replicate", n, "a search the scenarios ask for (table case protocol replicate '" +
                                            name + "' is not one of them)");
  if (!it->second.second.empty())
    throw InputError(f, "replicate", n, "each search once ('" + name + "' is also in " + it->second.second + ")");
  it->second.second = f;
  const periscope::ReplicateSearch r = ReplicateSearchFromJson(j.at("search"));
  if (const std::string why = InvalidReplicateSearch(r, *it->second.first); !why.empty())
    throw InputError(f, "search", n, "a replicate record of this search: " + why);
  saved[j.at("key").get<std::string>()] = r;
}

}  // namespace shard_forms
}  // namespace

using shard_forms::Number;
using shard_forms::WholeOf;

std::string ReplicateTaskName(int table, const std::string& case_name,
                              periscope::SeaPerEvaluation protocol, int replicate) {
  return std::to_string(table) + " " + case_name + " " + periscope::ToString(protocol) + " " +
         std::to_string(replicate);
}

void ParseShardText(const std::string& text, int* shard, int* shards) {
  const auto slash = text.find('/');
  char* end = nullptr;
  bool ok = slash != std::string::npos && slash > 0 && slash + 1 < text.size();
  long i = 0, n = 0;
  if (ok) {
    i = std::strtol(text.c_str(), &end, 10);
    ok = end == text.c_str() + slash;
  }
  if (ok) {
    n = std::strtol(text.c_str() + slash + 1, &end, 10);
    ok = *end == '\0' && n >= 1 && n <= 4096 && i >= 0 && i < n;
  }
  if (!ok) throw InputError("command line", "--shard", 0, "i/n with 0 <= i < n <= 4096 (got '" + text + "')");
  *shard = static_cast<int>(i), *shards = static_cast<int>(n);
}

nlohmann::json ReplicateSearchJson(const periscope::ReplicateSearch& r) {
  return {{"protocol", periscope::ToString(r.protocol)}, {"replicate", r.replicate},
          {"stream_seed", r.stream_seed}, {"ok", r.ok},
          {"first_draw_rms_ft", Number(r.first_draw_rms_ft)}, {"best_seen_rms_ft", Number(r.best_seen_rms_ft)},
          {"ratio", Number(r.ratio)}, {"scaled_distance", Number(r.scaled_distance)},
          {"evaluations", r.evaluations}, {"best_seen_index", r.best_seen_index},
          {"best_seen_seed", r.best_seen_seed}, {"best_seen_x", r.best_seen_x}, {"status", r.status}};
}

periscope::ReplicateSearch ReplicateSearchFromJson(const nlohmann::json& j) {
  periscope::ReplicateSearch r;
  const std::string p = j.at("protocol").get<std::string>();
  if (p != periscope::ToString(periscope::SeaPerEvaluation::kFixed) &&
      p != periscope::ToString(periscope::SeaPerEvaluation::kRedraw))
    throw std::invalid_argument("protocol '" + p + "' is neither fixed nor redraw");
  r.protocol = shard_forms::ProtocolOf(j);
  r.replicate = WholeOf<int>(j, "replicate");
  r.stream_seed = WholeOf<std::uint64_t>(j, "stream_seed");
  r.ok = j.at("ok").get<bool>();
  r.first_draw_rms_ft = Number(j.at("first_draw_rms_ft"));
  r.best_seen_rms_ft = Number(j.at("best_seen_rms_ft"));
  r.ratio = Number(j.at("ratio"));
  r.scaled_distance = Number(j.at("scaled_distance"));
  r.evaluations = WholeOf<int>(j, "evaluations");
  r.best_seen_index = WholeOf<int>(j, "best_seen_index");
  r.best_seen_seed = WholeOf<std::uint64_t>(j, "best_seen_seed");
  r.best_seen_x = j.at("best_seen_x").get<std::vector<double>>();
  r.status = j.at("status").get<std::string>();
  return r;
}

std::string ReplicateShardHeader(int shard, int shards, std::size_t tasks) {
  return nlohmann::json{{"replicate_searches_file", 1}, {"shard", shard}, {"shards", shards}, {"tasks", tasks}}.dump();
}

std::string ReplicateShardLine(int table, const std::string& case_name,
                               periscope::SeaPerEvaluation protocol, int replicate,
                               const std::string& key, const periscope::ReplicateSearch& r) {
  return nlohmann::json{{"table", table}, {"case", case_name}, {"protocol", periscope::ToString(protocol)},
                        {"replicate", replicate}, {"key", key}, {"search", ReplicateSearchJson(r)}}
      .dump();
}

std::string InvalidReplicateSearch(const periscope::ReplicateSearch& r, const ReplicateRecordSpec& t) {
  const int most = t.max_evaluations;
  if (r.protocol != t.protocol || r.replicate != t.replicate)
    return std::string("search.protocol and search.replicate those of the record (") + periscope::ToString(t.protocol) + ", " +
           std::to_string(t.replicate) + ")";
  if (!(r.evaluations >= 0 && r.evaluations <= most))
    return "search.evaluations from 0 to the search's max_evaluations " + std::to_string(most) + ", got " +
           std::to_string(r.evaluations);
  if (!(r.best_seen_index >= -1 && r.best_seen_index < r.evaluations))
    return "search.best_seen_index from -1 to evaluations - 1 (" + std::to_string(r.evaluations - 1) + "), got " +
           std::to_string(r.best_seen_index);
  if (r.best_seen_index >= 0 && r.best_seen_x.size() != t.variables)
    return "search.best_seen_x of " + std::to_string(t.variables) + " design variables, got " +
           std::to_string(r.best_seen_x.size());
  if (r.best_seen_index < 0 && !r.best_seen_x.empty())
    return "no search.best_seen_x when nothing was seen (best_seen_index -1)";
  for (double x : r.best_seen_x)
    if (!std::isfinite(x)) return "finite search.best_seen_x";
  if (r.ok && (r.best_seen_index < 0 || !(r.first_draw_rms_ft > 0) || !std::isfinite(r.best_seen_rms_ft)))
    return "an ok search to have a first draw and a best seen RMS";
  return "";
}

std::map<std::string, periscope::ReplicateSearch> ReadReplicateShardFiles(
    const std::vector<std::string>& files, const std::vector<ReplicateRecordSpec>& specs) {
  shard_forms::Expected expected;
  for (const ReplicateRecordSpec& s : specs) expected[s.name] = {&s, ""};
  std::map<std::string, periscope::ReplicateSearch> saved;
  for (const std::string& f : files) {
    std::istringstream in(ReadDataFile(f, 1ull << 30, "file"));
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (line.empty()) continue;
      const nlohmann::json j = shard_forms::ParseLine(f, line, n);
      if (n == 1) {
        shard_forms::CheckHeader(f, j, specs.size());
        continue;
      }
      try {
        shard_forms::TakeRecord(f, n, j, expected, saved);
      } catch (const nlohmann::json::exception& e) {
        throw InputError(f, "search", n, std::string("a replicate record (") + e.what() + ")");
      } catch (const std::invalid_argument& e) {
        throw InputError(f, "search", n, std::string("a replicate record (") + e.what() + ")");
      }
    }
  }
  for (const auto& [name, seen] : expected)
    if (seen.second.empty())
      throw InputError(files.empty() ? "shard files" : files.front(), "replicate", 0,
                       "shard files that cover every search of the scenarios (missing: table case protocol replicate '" +
                           name + "')");
  return saved;
}

}  // namespace smc::ensemble
