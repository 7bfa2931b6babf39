// smc_repro: regenerates the chapter's tables and figures from scenario files.
//   smc_repro run --scenario scenarios/table13.yaml [--out reports/table13] [--strict]
//   smc_repro reproduce --scenarios scenarios --out reports [--jobs 2] [--strict]
//   smc_repro check --scenario FILE        (parse only)
//   smc_repro diff OLD NEW                 (report trees cell by cell; pipeline/diff/)
//   smc_repro ensemble --scenario F [--threads N] [--shard i/n] [--members N]   (or under mpirun)
//                      [--wave-loads libm|vectorised] [--sea-redraw realisation|phases]
//   smc_repro merge --scenario F --out DIR shard-*.jsonl
//   smc_repro replicates --scenarios DIR --shard i/n --out SHARDS   (or under mpirun)
//   smc_repro merge --scenarios DIR --out REPORTS SHARDS/replicates-shard-*.jsonl
// Exit status (cli_outcome.h): 0 done, 1 a numerical failure recorded in the report,
// 2 bad input (nothing written), 3 an I/O or resource failure.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "pipeline/common/input_error.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/diff/diff_cli.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/runner/cli_outcome.h"
#include "pipeline/runner/ensemble_job.h"
#include "pipeline/runner/job.h"
#include "pipeline/runner/replicate_shard_job.h"
#include "pipeline/runner/report_store.h"
#include "pipeline/runner/reproduce.h"
#include "pipeline/runner/watch.h"
#include "pipeline/runner/simulation_job.h"

namespace fs = std::filesystem;
using namespace smc;

namespace {

// smc_repro merge --scenarios DIR: `reproduce` of DIR with every replicate search r >= 1 taken
// from the shard files (replicate_shard_job.h), none searched again.
int MergeReplicates(const std::string& dir, const std::vector<std::string>& files, const std::string& out,
                    bool strict) {
  std::vector<scenario::Scenario> scenarios;
  for (const auto& f : runner::ScenarioFiles(dir)) scenarios.push_back(scenario::LoadScenario(f));
  periscope::Session session;
  session.PreloadReplicates(runner::ReadReplicateShards(files, runner::ReplicateTasks(scenarios), scenarios), true);
  try {
    // No result store: the reports rest on the shard files, which the store does not follow.
    return runner::Reproduce(dir, out.empty() ? "reports" : out, 2, strict, session,
                     runner::ReportStore(runner::StoreChoice{false, ""}));
  } catch (const std::out_of_range& e) {  // a saved search of other inputs (Session::PreloadedReplicate)
    throw InputError(files.front(), "key", 0, std::string("searches of these scenarios' inputs: ") + e.what());
  }
}

int Run(const std::string& scenario_file, std::string out_dir, bool strict,
        const runner::StoreChoice& store_choice) {
  const runner::LoadedScenario l = runner::LoadScenarioRecorded(scenario_file);
  const scenario::Scenario& s = l.scenario;
  if (out_dir.empty()) out_dir = (fs::path("reports") / s.name).string();
  report::CheckReportTarget(out_dir);
  const runner::ReportStore store(store_choice);
  std::optional<runner::StoredRun> run = store.Lookup(l);
  if (!run) {
    const render::RendererWarmUp warm_up = runner::PrepareRendererFor(s);  // OSMesa loads meanwhile
    periscope::Session session;
    run = store.Compute(l, session);
  }
  if (store.enabled()) runner::Milestone(s.name + ": " + run->why);
  const runner::JobOutput& o = run->output;
  if (run->reused) {
    runner::CommitUnlessInPlace(out_dir, o);  // an unchanged report already there stays
  } else {
    o.files.Commit(out_dir);
  }
  std::cout << s.name << ": " << o.summary << "\nreport: " << out_dir << "/table.md\n";
  return runner::Announce(s.name, o, out_dir).ExitCode(strict);
}

// smc_repro store prune: entries not used for --keep-days, then the least recently used over
// --max-mib.
int PruneStore(const runner::StoreChoice& choice, double keep_days, double max_mib) {
  if (keep_days < 0 && max_mib <= 0)
    throw InputError("command line", "--keep-days", 0, "--keep-days N and/or --max-mib M (what to prune)");
  const store::Store st = store::Store::Open(choice.dir.empty() ? SMC_DEFAULT_STORE_DIR : choice.dir);
  const store::PruneResult r = st.Prune({keep_days, static_cast<std::uint64_t>(std::max(0.0, max_mib) * 1048576.0)});
  std::cout << "store " << st.dir() << ": removed " << r.entries_removed << " entries (" << r.bytes_removed
            << " bytes) and " << r.temporaries_removed << " temporaries of finished runs; kept "
            << r.entries_kept << " entries (" << r.bytes_kept << " bytes)";
  if (r.foreign_left > 0) std::cout << "; left alone " << r.foreign_left << " files that are not its entries";
  std::cout << "\n";
  return runner::kExitDone;
}

// Every option of every command, filled by CLI11 while parsing.
struct CommandLine {
  std::string scenario_file, out_dir, scenarios_dir = "scenarios";
  int jobs = 2;
  bool strict = false;
  std::string store_dir;
  bool no_store = false;
  runner::WatchOptions watch_options;
  double keep_days = -1.0, max_mib = 0.0;
  runner::EnsembleCommand ens;  // kind ensemble: threads, shards, MPI (ensemble_job.h)
  std::vector<std::string> shard_files;
  std::string merge_scenarios;
  runner::SpeedOverrides merge_speed;
  runner::ReplicateShardCommand rep;  // replicate searches of Tables 15-17 (replicate_shard_job.h)
};

// The subcommands, to ask which one was chosen.
struct Commands {
  CLI::App* run = nullptr;
  CLI::App* reproduce = nullptr;
  CLI::App* watch = nullptr;
  CLI::App* prune = nullptr;
  CLI::App* check = nullptr;
  CLI::App* ensemble = nullptr;
  CLI::App* merge = nullptr;
  CLI::App* replicates = nullptr;
};

void AddStoreOptions(CLI::App* command, CommandLine& c) {
  command->add_option("--store", c.store_dir, "result store folder (default: the build's, under build/)");
  command->add_flag("--no-store", c.no_store, "compute everything, keep nothing (also SMC_NO_STORE=1)");
}

// run, reproduce and watch: the commands that regenerate reports from scenario files.
void AddReportCommands(CLI::App& app, CommandLine& c, Commands& cmd) {
  cmd.run = app.add_subcommand("run", "run one scenario");
  cmd.run->add_option("--scenario", c.scenario_file, "scenario YAML file")->required();
  cmd.run->add_option("--out", c.out_dir, "report folder (default reports/<scenario name>)");
  cmd.run->add_flag("--strict", c.strict, "exit 1 also when a calibration did not converge");
  AddStoreOptions(cmd.run, c);
  cmd.reproduce = app.add_subcommand("reproduce", "run every scenario and write reports/index.md");
  cmd.reproduce->add_option("--scenarios", c.scenarios_dir, "folder of scenario files")->capture_default_str();
  cmd.reproduce->add_option("--out", c.out_dir, "reports folder (default reports)");
  cmd.reproduce->add_option("--jobs", c.jobs, "parallel runs")->check(CLI::Range(1, 64))->capture_default_str();
  cmd.reproduce->add_flag("--strict", c.strict, "exit 1 also when a calibration did not converge");
  AddStoreOptions(cmd.reproduce, c);
  runner::WatchOptions& w = c.watch_options;
  cmd.watch = app.add_subcommand("watch", "keep the reports of a scenario folder up to date: re-run what a save changes");
  cmd.watch->add_option("--scenarios", w.scenarios_dir, "folder of scenario files")->capture_default_str();
  cmd.watch->add_option("--out", w.out, "reports folder")->capture_default_str();
  cmd.watch->add_option("--jobs", w.jobs, "parallel runs")->check(CLI::Range(1, 64))->capture_default_str();
  cmd.watch->add_flag("--poll", w.poll, "poll the folders instead of inotify");
  cmd.watch->add_option("--passes", w.max_passes, "end after N passes after the first (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  AddStoreOptions(cmd.watch, c);
}

// store prune and check.
void AddStoreAndCheckCommands(CLI::App& app, CommandLine& c, Commands& cmd) {
  auto* store_command = app.add_subcommand("store", "manage the result store");
  store_command->require_subcommand(1);
  cmd.prune = store_command->add_subcommand("prune", "remove entries by age and size");
  cmd.prune->add_option("--store", c.store_dir, "result store folder (default: the build's)");
  cmd.prune->add_option("--keep-days", c.keep_days, "remove entries not used for more than N days")
      ->check(CLI::NonNegativeNumber);
  cmd.prune->add_option("--max-mib", c.max_mib, "then the least recently used until the store fits M MiB")
      ->check(CLI::PositiveNumber);
  cmd.check = app.add_subcommand("check", "parse a scenario and print the resolved form");
  cmd.check->add_option("--scenario", c.scenario_file, "scenario YAML file")->required();
}

void AddEnsembleCommand(CLI::App& app, CommandLine& c, Commands& cmd) {
  runner::EnsembleCommand& ens = c.ens;
  CLI::App* ensemble = cmd.ensemble =
      app.add_subcommand("ensemble", "run an ensemble scenario (threads, --shard i/n, mpirun)");
  ensemble->add_option("--scenario", ens.scenario_file, "ensemble scenario YAML file")->required();
  ensemble->add_option("--out", ens.out_dir, "report (or shard) folder (default reports/<name>)");
  ensemble->add_option("--threads", ens.threads, "local threads (default 2)")->check(CLI::Range(1, 256));
  ensemble->add_option("--members", ens.members, "member count instead of the scenario's");
  ensemble->add_option("--shard", ens.shard, "i/n: run shard i of n into <out>/shard-i-of-n.jsonl");
  ensemble->add_option("--checkpoint", ens.checkpoint, "members file to resume from and append to");
  ensemble->add_flag("--mpi", ens.mpi, "split members over MPI ranks (implied under mpirun / srun)");
  ensemble->add_flag("--rerun-failed", ens.rerun_failed, "re-run checkpointed members that failed");
  ensemble->add_flag("--quiet", ens.quiet, "no progress lines");
  ensemble->add_option("--wave-loads", ens.speed.wave_loads, "libm | vectorised: overrides the scenario's wave_loads");
  ensemble->add_option("--sea-redraw", ens.speed.sea_redraw, "realisation | phases: overrides the scenario's sea_redraw");
  AddStoreOptions(ensemble, c);
}

// merge (ensemble or replicate shards) and replicates.
void AddShardCommands(CLI::App& app, CommandLine& c, Commands& cmd) {
  cmd.merge = app.add_subcommand("merge", "join ensemble shard files into the report");
  cmd.merge->add_option("--scenario", c.scenario_file, "the ensemble scenario of the shards");
  cmd.merge->add_option("--scenarios", c.merge_scenarios, "or: the folder of the replicate shards' scenarios");
  cmd.merge->add_option("--out", c.out_dir, "report folder (default reports/<name>)");
  cmd.merge->add_option("--wave-loads", c.merge_speed.wave_loads, "the --wave-loads the shards ran with");
  cmd.merge->add_option("--sea-redraw", c.merge_speed.sea_redraw, "the --sea-redraw the shards ran with");
  cmd.merge->add_option("shards", c.shard_files, "shard files (shard-i-of-n.jsonl, replicates-shard-i-of-n.jsonl)")
      ->required();
  runner::ReplicateShardCommand& rep = c.rep;
  cmd.replicates =
      app.add_subcommand("replicates", "run the replicate searches of a scenario folder (--shard i/n, mpirun)");
  cmd.replicates->add_option("--scenarios", rep.scenarios_dir, "folder of scenario files")->capture_default_str();
  cmd.replicates->add_option("--out", rep.out_dir, "folder of the shard file (default .)");
  cmd.replicates->add_option("--shard", rep.shard, "i/n: run shard i of n into <out>/replicates-shard-i-of-n.jsonl");
  cmd.replicates->add_option("--threads", rep.threads, "local threads (default 2)")->check(CLI::Range(1, 256));
}

// Runs the chosen command; its exit status (cli_outcome.h).
int RunChosen(const CommandLine& c, const Commands& cmd, const diff::DiffCommand& diff_command) {
  const runner::StoreChoice store_choice = runner::StoreChoiceFrom(c.store_dir, c.no_store);
  if (*cmd.run) return Run(c.scenario_file, c.out_dir, c.strict, store_choice);
  if (*cmd.reproduce) {
    periscope::Session session;  // shared by every job of this command
    return runner::Reproduce(c.scenarios_dir, c.out_dir.empty() ? "reports" : c.out_dir, c.jobs, c.strict, session,
                             runner::ReportStore(store_choice));
  }
  if (*cmd.watch) return runner::RunWatch(c.watch_options, runner::ReportStore(store_choice), std::cout);
  if (*cmd.prune) return PruneStore(runner::StoreChoiceFrom(c.store_dir, false), c.keep_days, c.max_mib);
  if (*cmd.replicates) return runner::RunReplicateShardCommand(c.rep);
  if (*cmd.merge && !c.merge_scenarios.empty())
    return MergeReplicates(c.merge_scenarios, c.shard_files, c.out_dir, c.strict);
  if (*cmd.merge && c.scenario_file.empty())
    throw InputError("command line", "--scenario", 0,
                     "--scenario FILE (ensemble shards) or --scenarios DIR (replicate shards)");
  if (diff_command.Chosen()) return diff_command.Run(std::cout);
  if (*cmd.ensemble) {
    runner::EnsembleCommand ens = c.ens;
    ens.store = store_choice;
    return runner::RunEnsembleCommand(ens);
  }
  if (*cmd.merge) return runner::MergeEnsembleCommand(c.scenario_file, c.shard_files, c.out_dir, c.merge_speed);
  if (*cmd.check) {
    const scenario::Scenario s = scenario::LoadScenario(c.scenario_file);
    std::cout << s.resolved().dump(2) << "\n";
  }
  return runner::kExitDone;
}

}  // namespace

int main(int argc, char** argv) {
  runner::QuietLibraries(argv[0]);
  CLI::App app{"Reproduce the sliding mode depth-control chapter from scenario files"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::function<std::string()>(runner::VersionText));  // only when asked: provenance reads the git index
  app.footer(runner::HelpFooter());
  CommandLine c;
  Commands cmd;
  AddReportCommands(app, c, cmd);
  AddStoreAndCheckCommands(app, c, cmd);
  diff::DiffCommand diff_command(app);  // smc_repro diff OLD NEW (pipeline/diff/)
  AddEnsembleCommand(app, c, cmd);
  AddShardCommands(app, c, cmd);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? runner::kExitDone : runner::kExitBadInput;
  }
  runner::EndProcess(runner::Guarded([&]() -> int { return RunChosen(c, cmd, diff_command); }));
}
