// `smc_repro ensemble` (threads, --shard i/n, MPI ranks, checkpoint / resume) and
// `smc_repro merge` (shards into the report): ensemble_job.h.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "pipeline/common/input_error.h"
#include "pipeline/ensemble/mpi_members.h"
#include "pipeline/ensemble/shard_run.h"
#include "pipeline/ensemble/shards.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/runner/cli_outcome.h"
#include "pipeline/runner/ensemble_job.h"
#include "pipeline/runner/periscope_ensemble_job.h"

namespace smc::runner {
namespace {

namespace fs = std::filesystem;
using ensemble::MemberResult;

struct Loaded {
  scenario::Scenario s;
  scenario::EnsembleSpec spec;
  nlohmann::json overrides = nlohmann::json::object();  // flag -> value (SpeedOverrides)
};

Loaded Load(const std::string& file, long long members_override, const SpeedOverrides& speed = {}) {
  Loaded l{scenario::LoadScenario(file), {}};
  if (l.s.kind() != scenario::Kind::kEnsemble)
    throw InputError(file, "kind", 0, "kind ensemble for `smc_repro ensemble` / `merge`");
  l.spec = l.s.Spec<scenario::EnsembleSpec>();
  nlohmann::json resolved = l.s.resolved();
  scenario::ApplyEnsembleSpeedOverrides(l.s.file, speed, l.spec.periscope.setup, resolved, l.overrides);
  periscope::Session session;  // this command's (one scenario)
  ResolvePeriscopeEnsemble(l.s, l.spec, session);
  if (members_override == 0 || members_override < -1)
    throw InputError("command line", "--members", 0,
                     "a member count >= 1 (got " + std::to_string(members_override) + ")");
  if (members_override > 0) {
    l.spec.plan.members = static_cast<std::uint64_t>(members_override);
    l.spec.full_size_members = std::max(l.spec.full_size_members, l.spec.plan.members);
    if (const std::string why = scenario::EnsembleSizeProblem(l.spec, l.spec.plan.members);
        !why.empty())
      throw InputError(file, "--members", 0, why);
  }
  // An integer in every path (YAML numbers are read as doubles): the fingerprint of the
  // resolved scenario must not depend on whether the count was overridden.
  resolved["ensemble"]["members"] = l.spec.plan.members;
  l.s.resolved_json = std::make_shared<const nlohmann::json>(std::move(resolved));
  return l;
}

ensemble::MembersFileHeader Header(const Loaded& l, std::uint64_t shard, std::uint64_t shards) {
  return {l.s.name, ensemble::Fingerprint(l.s.resolved().dump()), l.spec.plan.seed,
          l.spec.plan.members, shard, shards, l.spec.plan.cases.size(), l.spec.plan.designs.size()};
}

// The store key of an ensemble's members: its resolved scenario (the member count and speed
// choices included: the header's fingerprint), seed and shape.
std::string MembersKey(const Loaded& l) {
  const ensemble::MembersFileHeader h = Header(l, 0, 1);
  return ResultKey("ensemble-members", {h.fingerprint, std::to_string(h.seed), std::to_string(h.members),
                                        std::to_string(h.cases), std::to_string(h.designs)});
}

// The members kept under `key`, when they are this run's (every member, its header the run's);
// otherwise none, with a sentence on stderr when an entry was there but unusable.
std::vector<MemberResult> StoredMembers(const store::Store& st, const std::string& key, const Loaded& l,
                                        bool quiet) {
  std::string problem;
  const std::optional<std::string> text = st.Get(key, &problem);
  if (!problem.empty()) std::cerr << "store: " << problem << "\n";
  if (!text) return {};
  const ensemble::MembersFileHeader want = Header(l, 0, 1);
  try {
    ensemble::MembersFile f = ensemble::ParseMembersFile(st.dir() + "/entries/" + key, *text);
    if (f.torn_last_line || f.members.size() != want.members || !ensemble::OtherRun(f.header, want, true).empty())
      throw std::invalid_argument("not every member of this run");
    if (!quiet) std::cerr << l.s.name << ": " << f.members.size() << " members from the result store (" << st.dir() << ")\n";
    return std::move(f.members);
  } catch (const std::exception& e) {
    std::cerr << "store: the members under " << key << " cannot be used (" << e.what() << "); they are recomputed\n";
    return {};
  }
}

// Adds table.md's header and result.json (scenario, provenance, execution) as RunJob does.
void Finish(const Loaded& l, JobOutput& out, report::Provenance prov,
            double wall_s, double cpu_s, std::uint64_t members_run, int workers,
            std::uint64_t runs_per_member, const std::string& none_computed_because = "merged from members files") {
  const scenario::Scenario& s = l.s;
  prov.wall_time_s = wall_s;
  prov.process_time_s = cpu_s;
  if (!l.overrides.empty()) out.provenance["command_line_overrides"] = l.overrides;
  nlohmann::json result = out.result;
  result["scenario"] = s.resolved();
  AddEnsembleSpeed(out, members_run, runs_per_member, cpu_s, workers, none_computed_because);
  result["provenance"] = report::ToJson(prov);
  result["provenance"].update(out.provenance);
  result["execution"] = {{"members_computed_here", members_run}, {"workers", workers}};
  result["summary"] = {{"cells_compared", 0}, {"cells_outside_tolerance", 0},
                       {"solver_failures", out.solver_failures}, {"text", out.summary}};
  out.files.Add("table.md", ReportHeader(s, out.title, prov) + out.markdown);
  out.files.Add("result.json", result.dump(2) + "\n");
}

}  // namespace

// The command line's combinations that mean nothing, refused (exit 2) before anything runs.
void CheckEnsembleFlags(const EnsembleCommand& c, bool mpi) {
  if (mpi && !c.shard.empty())
    throw InputError("command line", "--shard", 0, "either MPI ranks or --shard, not both");
  if (!c.shard.empty() && !c.checkpoint.empty())
    throw InputError("command line", "--checkpoint", 0,
                     "no --checkpoint with --shard (a shard's file, <out>/shard-i-of-n.jsonl, is its own checkpoint)");
  if (c.rerun_failed && c.shard.empty() && c.checkpoint.empty())
    throw InputError("command line", "--rerun-failed", 0,
                     "a members file to re-run failed members of: --checkpoint FILE or --shard i/n");
}

// The members file of this process: the shard's output, or the checkpoint asked for (one per
// rank), or "" (none).
std::string MembersFilePath(const EnsembleCommand& c, const std::string& out_dir, bool mpi,
                            std::uint64_t shard, std::uint64_t shards) {
  const std::string of = std::to_string(shard) + "-of-" + std::to_string(shards);
  if (!c.shard.empty()) return (fs::path(out_dir) / ("shard-" + of + ".jsonl")).string();
  if (!c.checkpoint.empty()) return mpi ? c.checkpoint + ".rank-" + of : c.checkpoint;
  return "";
}

int RunEnsembleCommand(const EnsembleCommand& c) {
  const report::Provenance prov = report::CollectProvenance();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  const bool mpi = c.mpi || ensemble::LaunchedByMpi();
  CheckEnsembleFlags(c, mpi);
  Loaded l = Load(c.scenario_file, c.members, c.speed);
  const int threads = c.threads > 0 ? c.threads : DefaultEnsembleThreads();
  std::uint64_t shard = 0, shards = 1;
  if (!c.shard.empty()) {
    try {
      ensemble::ParseShard(c.shard, &shard, &shards);
    } catch (const std::invalid_argument& e) {
      throw InputError("command line", "--shard", 0, e.what());
    }
  }
  const std::string out_dir = c.out_dir.empty() ? (fs::path("reports") / l.s.name).string() : c.out_dir;
  // The report's folder is checked before anything is computed (again when it is committed).
  if (c.shard.empty()) report::CheckReportTarget(out_dir);
  ensemble::MpiContext ctx;
  if (mpi) {
    ctx = ensemble::MpiStart();
    shard = static_cast<std::uint64_t>(ctx.rank);
    shards = static_cast<std::uint64_t>(ctx.size);
  }
  const std::string prefix = shards > 1 ? "[" + std::to_string(shard) + "/" + std::to_string(shards) + "] " : "";
  try {
    // The members file is opened (created, or checked and resumed) before the designs are
    // prepared: a file of another run, or one that cannot be written, costs no computing.
    const std::string file = MembersFilePath(c, out_dir, mpi, shard, shards);
    std::vector<MemberResult> done;
    std::unique_ptr<ensemble::MembersWriter> writer;
    if (!file.empty())
      writer = std::make_unique<ensemble::MembersWriter>(file, Header(l, shard, shards),
                                                         c.rerun_failed, &done);
    const ensemble::PreparedEnsemble e = ensemble::PrepareEnsemble(l.spec.plan);
    if (!e.ok()) {
      std::cerr << "error: " << l.s.file << ": a design could not be prepared: " << e.Failures() << "\n";
      if (mpi) ensemble::MpiAbort(ctx, 1);
      return 1;
    }
    const ensemble::ShardRange range = ensemble::ShardMembers(l.spec.plan.members, shard, shards);
    // A local run: its members from the store when the same members were run before.
    const std::optional<store::Store> st = file.empty() && !mpi ? OpenStore(c.store) : std::nullopt;
    const std::string members_key = st ? MembersKey(l) : "";
    if (st) done = StoredMembers(*st, members_key, l, c.quiet);
    const std::size_t reused = done.size();
    const std::vector<MemberResult> mine =
        ensemble::RunRange(e, range, std::move(done), threads, writer.get(), prefix, c.quiet);
    if (st && mine.size() > reused) {
      const std::string problem = st->Put(members_key, ensemble::MembersFileText(Header(l, 0, 1), mine));
      if (!problem.empty()) std::cerr << "store: could not keep the members (" << problem << "); the run goes on\n";
    }
    if (!c.shard.empty()) {
      std::cout << l.s.name << ": shard " << shard << "/" << shards << ", members [" << range.first
                << ", " << range.last << ") in " << file << "\njoin the shards with: smc_repro merge --scenario "
                << c.scenario_file << " --out DIR " << out_dir << "/shard-*-of-" << shards << ".jsonl\n";
      return 0;
    }
    const std::vector<MemberResult> all = ensemble::GatherMembers(ctx, mine);
    if (ctx.rank == 0) {
      JobOutput out = AssembleEnsembleReport(l.s, l.spec, e, all);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      Finish(l, out, prov, wall, double(std::clock() - cpu0) / CLOCKS_PER_SEC,
             range.last - range.first - reused, threads * int(shards), RunsPerMember(e),
             "every member was taken from the result store");
      out.files.Commit(out_dir);
      std::cout << l.s.name << ": " << out.summary << "\nreport: " << out_dir << "/table.md\n";
    }
    ensemble::MpiStop(ctx);
    return 0;
  } catch (...) {
    // The exit status of the failure (cli_outcome.h), the same for every rank.
    const int code = ExitForCurrentException(prefix);
    if (mpi) ensemble::MpiAbort(ctx, code);
    return code;
  }
}

int MergeEnsembleCommand(const std::string& scenario_file, const std::vector<std::string>& files,
                         const std::string& out_dir_in, const SpeedOverrides& speed) {
  const report::Provenance prov = report::CollectProvenance();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  if (files.empty()) throw InputError(scenario_file, "shards", 0, "at least one shard file");
  std::vector<ensemble::MembersFile> shards;
  for (const std::string& f : files) shards.push_back(ensemble::ReadMembersFile(f));
  Loaded l = Load(scenario_file, static_cast<long long>(shards[0].header.members), speed);
  const std::string out_dir = out_dir_in.empty() ? (fs::path("reports") / l.s.name).string() : out_dir_in;
  report::CheckReportTarget(out_dir);  // before anything is computed
  const std::vector<MemberResult> all = ensemble::MergeMembers(files, shards, Header(l, 0, 1));
  const ensemble::PreparedEnsemble e = ensemble::PrepareEnsemble(l.spec.plan);
  if (!e.ok()) throw InputError(scenario_file, "ensemble", 0, "designs that prepare: " + e.Failures());
  JobOutput out = AssembleEnsembleReport(l.s, l.spec, e, all);
  Finish(l, out, prov, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(),
         double(std::clock() - cpu0) / CLOCKS_PER_SEC, 0, 1, RunsPerMember(e));
  out.files.Commit(out_dir);
  std::cout << l.s.name << ": merged " << files.size() << " shards, " << out.summary
            << "\nreport: " << out_dir << "/table.md\n";
  return 0;
}

}  // namespace smc::runner
