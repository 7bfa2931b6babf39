// `smc_repro replicates` (replicate_shard_job.h); the shard files' forms are the ensemble
// stage's (ensemble/replicate_shard_file.h).
#include "pipeline/runner/replicate_shard_job.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "pipeline/common/input_error.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/ensemble/replicate_shard_file.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/runner/cli_outcome.h"
#include "pipeline/scenario/optimisation_spec.h"

namespace fs = std::filesystem;

namespace smc::runner {
namespace {

// The table scenarios that run replicates (the tables do; figures and other kinds do not).
const scenario::OptimisationScenario* TableWithReplicates(const scenario::Scenario& s) {
  if (s.kind() != scenario::Kind::kOptimisation) return nullptr;
  const auto& o = s.Spec<scenario::OptimisationScenario>();
  return o.table != 0 && o.replicates.replicates > 0 ? &o : nullptr;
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
  if (!text.empty()) return ensemble::ParseShardText(text, shard, shards);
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
  return ensemble::ReplicateTaskName(table, case_name, protocol, replicate);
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
  report::CheckFileTarget(path, ensemble::kReplicateShardFileTag);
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
    const std::string key = periscope::ReplicateKey(s.model, sea, initial, o.setup, t.protocol, t.replicate);
    return ensemble::ReplicateShardLine(t.table, t.case_name, t.protocol, t.replicate, key, r);
  });
  std::string text = ensemble::ReplicateShardHeader(shard, shards, all.size()) + "\n";
  for (const auto& l : lines) text += l + "\n";
  if (!c.out_dir.empty()) fs::create_directories(c.out_dir);
  report::WriteFileAtomically(path, text);
  std::cout << "replicates: wrote " << mine.size() << " searches to " << path << "\n";
  return kExitDone;
}

std::map<std::string, periscope::ReplicateSearch> ReadReplicateShards(const std::vector<std::string>& files,
                                                                      const std::vector<ReplicateTask>& tasks,
                                                                      const std::vector<scenario::Scenario>& scenarios) {
  std::vector<ensemble::ReplicateRecordSpec> expected;
  for (const ReplicateTask& t : tasks) {
    const auto& o = scenarios[t.scenario].Spec<scenario::OptimisationScenario>();
    expected.push_back({t.Name(), t.protocol, t.replicate,
                        periscope::VariableNames(o.initial[t.case_index].scheme).size(),
                        o.setup.options.max_evaluations});
  }
  return ensemble::ReadReplicateShardFiles(files, expected);
}

}  // namespace smc::runner
