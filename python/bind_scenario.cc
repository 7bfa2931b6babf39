// smc_depth._run_scenario and _ensemble: a whole scenario, as `smc_repro run` and `smc_repro
// ensemble` run it (pipeline/runner/job.h, ensemble_job.h). The package's run_scenario and
// ensemble (smc_depth/__init__.py) turn the JSON they return into dicts and arrays.
//
// A scenario is a file, or text (YAML or JSON: a Python dict dumped) loaded by the same strict
// rules (scenario::LoadScenarioText) under a path that names it in messages and whose folder
// resolves its relative paths.
#include <pybind11/stl.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/common/input_error.h"
#include "pipeline/ensemble/ensemble.h"
#include "pipeline/ensemble/worker_cpu.h"
#include "pipeline/periscope/session.h"
#include "pipeline/report/provenance.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/runner/ensemble_job.h"
#include "pipeline/runner/job.h"
#include "pipeline/runner/periscope_ensemble_job.h"
#include "pipeline/scenario/scenario.h"
#include "python/bind_support.h"
#include "python/bindings.h"
#include "python/interrupt.h"

namespace smc::py_binding {
namespace {

scenario::Scenario Load(const std::optional<std::string>& text, const std::string& path) {
  return text ? scenario::LoadScenarioText(*text, path) : scenario::LoadScenario(path);
}

// The content of the report's file `name` ("" when it has none).
std::string FileOf(const runner::JobOutput& o, const std::string& name) {
  for (const auto& [n, content] : o.files.files())
    if (n == name) return content;
  return "";
}

// What a call returns: result.json (text), members.jsonl (text, ensembles), the summary line,
// whether a solver failed, and the documented outcomes that are not failures.
py::dict Returned(const runner::JobOutput& o) {
  py::dict d;
  d["result_json"] = py::bytes(FileOf(o, "result.json"));
  d["members_jsonl"] = py::bytes(FileOf(o, "members.jsonl"));
  d["summary"] = o.summary;
  d["solver_failures"] = o.solver_failures;
  d["not_converged"] = o.not_converged;
  d["files"] = [&] {
    std::vector<std::string> names;
    for (const auto& f : o.files.files()) names.push_back(f.first);
    return names;
  }();
  return d;
}

// A report folder that must not be written, or a write the system refused.
template <class Work>
auto Writing(const std::string& out, Work&& work) {
  try {
    return work();
  } catch (const report::OutputRefused& e) {
    throw InputError(out, "out", 0, e.what());
  }
}

// `smc_repro run`: RunJob with a session of its own; the report committed into `out` when one
// is given (checked before anything is computed, as the command line does).
runner::JobOutput RunScenario(const scenario::Scenario& s, const std::optional<std::string>& out) {
  if (out) Writing(*out, [&] { report::CheckReportTarget(*out); return 0; });
  periscope::Session session;
  runner::JobOutput o = runner::RunJob(s, session);
  if (out) Writing(*out, [&] { o.files.Commit(*out); return 0; });
  return o;
}

// `smc_repro ensemble --members N --threads T`: the plan of the scenario (its member count
// replaced by `members` when > 0, by the command line's rules), every member on `threads`
// local threads, the report assembled from them in member order as the command line does.
runner::JobOutput RunEnsemble(scenario::Scenario s, long long members, int threads,
                              const std::optional<std::string>& out) {
  if (s.kind() != scenario::Kind::kEnsemble)
    throw InputError(s.file, "kind", 0, "kind ensemble for smc_depth.ensemble (got " + scenario::ToString(s.kind()) + ")");
  if (members == 0 || members < -1) throw InputError("", "members", 0, "a member count >= 1 (got " + std::to_string(members) + ")");
  if (threads < 0 || threads > 256) throw InputError("", "threads", 0, "1 to 256 threads (got " + std::to_string(threads) + ")");
  if (out) Writing(*out, [&] { report::CheckReportTarget(*out); return 0; });
  scenario::EnsembleSpec spec = s.Spec<scenario::EnsembleSpec>();
  nlohmann::json resolved = s.resolved();
  periscope::Session session;
  runner::ResolvePeriscopeEnsemble(s, spec, session);
  if (members > 0) {
    spec.plan.members = static_cast<std::uint64_t>(members);
    spec.full_size_members = std::max(spec.full_size_members, spec.plan.members);
    if (const std::string why = scenario::EnsembleSizeProblem(spec, spec.plan.members); !why.empty())
      throw InputError(s.file, "members", 0, why);
  }
  resolved["ensemble"]["members"] = spec.plan.members;  // an integer, as the command line writes it
  s.resolved_json = std::make_shared<const nlohmann::json>(std::move(resolved));
  const ensemble::PreparedEnsemble e = ensemble::PrepareEnsemble(spec.plan);
  if (!e.ok()) throw InputError(s.file, "designs", 0, "designs that can be prepared on the nominal model: " + e.Failures());
  report::Provenance prov = report::CollectProvenance();
  const auto wall0 = std::chrono::steady_clock::now();
  const int workers = threads > 0 ? threads : runner::DefaultEnsembleThreads();
  ensemble::WorkerCpu cpu;
  const auto results = ensemble::RunMembers(e, 0, spec.plan.members, workers,
                                            [&](const ensemble::MemberResult&) { cpu.Mark(); });
  runner::JobOutput o = runner::AssembleEnsembleReport(s, spec, e, results);
  // table.md's header and result.json as the command line's ensemble adds them
  // (ensemble_shard_job.cc Finish): scenario, provenance with the speed, execution, summary.
  prov.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  prov.process_time_s = cpu.TotalSeconds();
  runner::AddEnsembleSpeed(o, spec.plan.members, runner::RunsPerMember(e), cpu.TotalSeconds(), workers);
  nlohmann::json result = o.result;
  result["scenario"] = s.resolved();
  result["provenance"] = report::ToJson(prov);
  result["provenance"].update(o.provenance);
  result["execution"] = {{"members_computed_here", spec.plan.members}, {"workers", workers}};
  result["summary"] = {{"cells_compared", 0}, {"cells_outside_tolerance", 0},
                       {"solver_failures", o.solver_failures}, {"text", o.summary}};
  o.files.Add("table.md", runner::ReportHeader(s, o.title, prov) + o.markdown);
  o.files.Add("result.json", result.dump(2) + "\n");
  if (out) Writing(*out, [&] { o.files.Commit(*out); return 0; });
  return o;
}

}  // namespace

void BindScenario(py::module_& m) {
  // A write the system refused (report_dir.h OutputIoError: the path and the reason) is an OSError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const report::OutputIoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  m.def(
      "_run_scenario",
      [](const std::optional<std::string>& text, const std::string& path, const std::optional<std::string>& out) {
        const runner::JobOutput o = Released([&] { return RunScenario(Load(text, path), out); });
        return Returned(o);
      },
      py::arg("text"), py::arg("path"), py::arg("out"),
      "The report of a scenario as `smc_repro run` makes it (runner/job.h RunJob); `out`: the "
      "report folder to commit it into, None for none. Use smc_depth.run_scenario.");
  m.def(
      "_ensemble",
      [](const std::optional<std::string>& text, const std::string& path, long long members, int threads,
         const std::optional<std::string>& out) {
        const runner::JobOutput o = Released([&] { return RunEnsemble(Load(text, path), members, threads, out); });
        return Returned(o);
      },
      py::arg("text"), py::arg("path"), py::arg("members"), py::arg("threads"), py::arg("out"),
      "The members and report of an ensemble scenario as `smc_repro ensemble` makes them "
      "(runner/ensemble_job.h). Use smc_depth.ensemble.");
}

}  // namespace smc::py_binding
