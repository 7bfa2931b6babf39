#include "pipeline/runner/replicate_shard_job.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "pipeline/common/data_file.h"
#include "pipeline/common/input_error.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/runner/cli_outcome.h"
#include "pipeline/scenario/optimisation_spec.h"

namespace fs = std::filesystem;

namespace smc::runner {
namespace {

constexpr const char* kFileTag = "{\"replicate_searches_file\":1";

// The table scenarios that run replicates (the tables do; figures and other kinds do not).
const scenario::OptimisationScenario* TableWithReplicates(const scenario::Scenario& s) {
  if (s.kind() != scenario::Kind::kOptimisation) return nullptr;
  const auto& o = s.Spec<scenario::OptimisationScenario>();
  return o.table != 0 && o.replicates.replicates > 0 ? &o : nullptr;
}

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double Number(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

nlohmann::json SearchJson(const periscope::ReplicateSearch& r) {
  return {{"protocol", periscope::ToString(r.protocol)}, {"replicate", r.replicate},
          {"stream_seed", r.stream_seed}, {"ok", r.ok},
          {"first_draw_rms_ft", Number(r.first_draw_rms_ft)}, {"best_seen_rms_ft", Number(r.best_seen_rms_ft)},
          {"ratio", Number(r.ratio)}, {"scaled_distance", Number(r.scaled_distance)},
          {"evaluations", r.evaluations}, {"best_seen_index", r.best_seen_index},
          {"best_seen_seed", r.best_seen_seed}, {"best_seen_x", r.best_seen_x}, {"status", r.status}};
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

periscope::ReplicateSearch SearchFromJson(const nlohmann::json& j) {
  periscope::ReplicateSearch r;
  const std::string p = j.at("protocol").get<std::string>();
  if (p != periscope::ToString(periscope::SeaPerEvaluation::kFixed) &&
      p != periscope::ToString(periscope::SeaPerEvaluation::kRedraw))
    throw std::invalid_argument("protocol '" + p + "' is neither fixed nor redraw");
  r.protocol = p == "redraw" ? periscope::SeaPerEvaluation::kRedraw : periscope::SeaPerEvaluation::kFixed;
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

// "" when the record `r` of task `t` is one a search of `o` can have produced, else why not.
std::string InvalidSearch(const periscope::ReplicateSearch& r, const ReplicateTask& t,
                          const scenario::OptimisationScenario& o) {
  const std::size_t variables = periscope::VariableNames(o.initial[t.case_index].scheme).size();
  const int most = o.setup.options.max_evaluations;
  if (r.protocol != t.protocol || r.replicate != t.replicate)
    return std::string("search.protocol and search.replicate those of the record (") + periscope::ToString(t.protocol) + ", " +
           std::to_string(t.replicate) + ")";
  if (!(r.evaluations >= 0 && r.evaluations <= most))
    return "search.evaluations from 0 to the search's max_evaluations " + std::to_string(most) + ", got " +
           std::to_string(r.evaluations);
  if (!(r.best_seen_index >= -1 && r.best_seen_index < r.evaluations))
    return "search.best_seen_index from -1 to evaluations - 1 (" + std::to_string(r.evaluations - 1) + "), got " +
           std::to_string(r.best_seen_index);
  if (r.best_seen_index >= 0 && r.best_seen_x.size() != variables)
    return "search.best_seen_x of " + std::to_string(variables) + " design variables, got " +
           std::to_string(r.best_seen_x.size());
  if (r.best_seen_index < 0 && !r.best_seen_x.empty())
    return "no search.best_seen_x when nothing was seen (best_seen_index -1)";
  for (double x : r.best_seen_x)
    if (!std::isfinite(x)) return "finite search.best_seen_x";
  if (r.ok && (r.best_seen_index < 0 || !(r.first_draw_rms_ft > 0) || !std::isfinite(r.best_seen_rms_ft)))
    return "an ok search to have a first draw and a best seen RMS";
  return "";
}

// The calibrated sea of a case, as Session::CalibrateAndOptimise gives it to the tables.
periscope::SeaCase CalibratedSea(const scenario::Scenario& s, const scenario::OptimisationScenario& o,
                                 std::size_t case_index, periscope::Session& session) {
  const periscope::Case& c = o.sea.cases[case_index];
  periscope::SeaCase sea = session.Sea(s.model, c);
  sea.spec.scales = session.CalibrationOf(s.model, sea, scenario::CaseCalibrationOf(o.sea, c.name)).scales;
  return sea;
}

int EnvInt(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : -1;
}

// The shard of this process: --shard, else the MPI rank under mpirun / srun, else 0 of 1.
void ChooseShard(const std::string& text, int* shard, int* shards) {
  if (!text.empty()) return ParseShardText(text, shard, shards);
  for (const auto& [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                                   std::pair{"PMI_RANK", "PMI_SIZE"}, std::pair{"SLURM_PROCID", "SLURM_NTASKS"}}) {
    if (EnvInt(rank) >= 0 && EnvInt(size) >= 1) {
      *shard = EnvInt(rank), *shards = EnvInt(size);
      return;
    }
  }
  *shard = 0, *shards = 1;
}

}  // namespace

std::string ReplicateTask::Name() const {
  return std::to_string(table) + " " + case_name + " " + periscope::ToString(protocol) + " " +
         std::to_string(replicate);
}

std::vector<ReplicateTask> ReplicateTasks(const std::vector<scenario::Scenario>& scenarios) {
  std::vector<ReplicateTask> tasks;
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const scenario::OptimisationScenario* o = TableWithReplicates(scenarios[k]);
    if (!o) continue;
    for (std::size_t i = 0; i < o->sea.cases.size(); ++i)
      for (periscope::SeaPerEvaluation p : o->replicates.protocols)
        for (int r = 1; r < o->replicates.replicates; ++r)
          tasks.push_back({o->table, o->sea.cases[i].name, p, r, k, i});
  }
  return tasks;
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

int RunReplicateShardCommand(const ReplicateShardCommand& c) {
  int shard = 0, shards = 1;
  ChooseShard(c.shard, &shard, &shards);
  if (c.threads < 1 || c.threads > 256) throw InputError("command line", "--threads", 0, "an integer in [1, 256]");
  std::vector<std::string> files;
  if (!fs::is_directory(c.scenarios_dir)) throw InputError(c.scenarios_dir, "--scenarios", 0, "a folder of scenario files");
  for (const auto& e : fs::directory_iterator(c.scenarios_dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<scenario::Scenario> scenarios;
  for (const auto& f : files) scenarios.push_back(scenario::LoadScenario(f));
  const std::vector<ReplicateTask> all = ReplicateTasks(scenarios);
  if (all.empty())
    throw InputError(c.scenarios_dir, "replicates", 0, "a table scenario with replicates.count >= 2 (no replicate search r >= 1 to run)");
  std::vector<ReplicateTask> mine;
  for (std::size_t t = 0; t < all.size(); ++t)
    if (static_cast<int>(t % shards) == shard) mine.push_back(all[t]);
  const std::string name = "replicates-shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".jsonl";
  const std::string path = (fs::path(c.out_dir.empty() ? "." : c.out_dir) / name).string();
  report::CheckFileTarget(path, kFileTag);
  Milestone("replicates: shard " + std::to_string(shard) + " of " + std::to_string(shards) + ", " +
            std::to_string(mine.size()) + " of " + std::to_string(all.size()) + " searches into " + path);

  periscope::Session session;
  const std::vector<std::string> lines = ParallelMap(mine, c.threads, [&](const ReplicateTask& t) {
    const scenario::Scenario& s = scenarios[t.scenario];
    const auto& o = s.Spec<scenario::OptimisationScenario>();
    const periscope::SeaCase sea = CalibratedSea(s, o, t.case_index, session);
    const periscope::Design& initial = o.initial[t.case_index];
    const periscope::ReplicateSearch r =
        periscope::RunReplicate(s.model, sea, initial, o.setup, t.protocol, t.replicate, session);
    const nlohmann::json line = {{"table", t.table}, {"case", t.case_name},
                                 {"protocol", periscope::ToString(t.protocol)}, {"replicate", t.replicate},
                                 {"key", periscope::ReplicateKey(s.model, sea, initial, o.setup, t.protocol, t.replicate)},
                                 {"search", SearchJson(r)}};
    return line.dump();
  });
  std::string text = nlohmann::json{{"replicate_searches_file", 1}, {"shard", shard}, {"shards", shards},
                                    {"tasks", all.size()}}.dump() + "\n";
  for (const auto& l : lines) text += l + "\n";
  if (!c.out_dir.empty()) fs::create_directories(c.out_dir);
  report::WriteFileAtomically(path, text);
  std::cout << "replicates: wrote " << mine.size() << " searches to " << path << "\n";
  return kExitDone;
}

std::map<std::string, periscope::ReplicateSearch> ReadReplicateShards(const std::vector<std::string>& files,
                                                                      const std::vector<ReplicateTask>& tasks,
                                                                      const std::vector<scenario::Scenario>& scenarios) {
  std::map<std::string, std::pair<std::size_t, std::string>> expected;  // task name -> (task, file seen in)
  for (std::size_t k = 0; k < tasks.size(); ++k) expected[tasks[k].Name()] = {k, ""};
  std::map<std::string, periscope::ReplicateSearch> saved;
  for (const std::string& f : files) {
    std::istringstream in(ReadDataFile(f, 1ull << 30, "file"));
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty()) continue;
      if (JsonTooDeepAt(line, 4) != std::string::npos)
        throw InputError(f, "search", n, "a replicate record (nested deeper than one is)");
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(line);
      } catch (const nlohmann::json::exception& e) {
        throw InputError(f, "json", n, std::string("one JSON object per line (") + e.what() + ")");
      }
      if (n == 1) {
        if (!j.is_object() || !j.contains("replicate_searches_file"))
          throw InputError(f, "replicate_searches_file", 1, "the header line of a shard file of `smc_repro replicates`");
        if (!j.contains("tasks") || !j.at("tasks").is_number_unsigned() || j.at("tasks").get<std::uint64_t>() != tasks.size())
          throw InputError(f, "tasks", 1, "a shard of these scenarios' " + std::to_string(tasks.size()) +
                                              " replicate searches, got " + (j.contains("tasks") ? j.at("tasks").dump() : "none"));
        continue;
      }
      try {
        const ReplicateTask t{WholeOf<int>(j, "table"), j.at("case").get<std::string>(),
                              j.at("protocol").get<std::string>() == "redraw" ? periscope::SeaPerEvaluation::kRedraw
                                                                             : periscope::SeaPerEvaluation::kFixed,
                              WholeOf<int>(j, "replicate")};
        const auto it = expected.find(t.Name());
        if (it == expected.end())
          throw InputError(f, "replicate", n, "a search the scenarios ask for (table case protocol replicate '" +
                                                  t.Name() + "' is not one of them)");
        if (!it->second.second.empty())
          throw InputError(f, "replicate", n, "each search once ('" + t.Name() + "' is also in " + it->second.second + ")");
        it->second.second = f;
        const ReplicateTask& task = tasks[it->second.first];
        const periscope::ReplicateSearch r = SearchFromJson(j.at("search"));
        const auto& o = scenarios[task.scenario].Spec<scenario::OptimisationScenario>();
        if (const std::string why = InvalidSearch(r, task, o); !why.empty())
          throw InputError(f, "search", n, "a replicate record of this search: " + why);
        saved[j.at("key").get<std::string>()] = r;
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

}  // namespace smc::runner
