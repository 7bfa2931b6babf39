// kind: ensemble: runs every member on local threads and reports (ensemble_job.h); the
// report's forms are the stage's (ensemble/ensemble_report.h).
#include "pipeline/runner/ensemble_job.h"

#include <algorithm>
#include <thread>

#include "pipeline/common/input_error.h"
#include "pipeline/common/progress.h"
#include "pipeline/ensemble/aggregate.h"
#include "pipeline/ensemble/claims.h"
#include "pipeline/ensemble/ensemble_figures.h"
#include "pipeline/ensemble/ensemble_report.h"
#include "pipeline/ensemble/worker_cpu.h"
#include "pipeline/runner/diagram_job.h"
#include "pipeline/runner/periscope_ensemble_job.h"

namespace smc::runner {
namespace {

using ensemble::CaseAggregate;

// The members a report is assembled from (run here, merged from shards, read from a
// checkpoint) are input: a missing or misplaced one is bad input (exit 2), not a failure.
void CheckMembers(const std::vector<ensemble::MemberResult>& members, std::uint64_t n,
                  const std::string& scenario_file) {
  if (members.size() != n)
    throw InputError(scenario_file, "ensemble.members", 0,
                     std::to_string(n) + " members, " + std::to_string(members.size()) + " given");
  for (std::uint64_t i = 0; i < n; ++i)
    if (members[i].member != i)
      throw InputError(scenario_file, "ensemble.members", 0,
                       "member " + std::to_string(i) + " at position " + std::to_string(i) + ", found " +
                           std::to_string(members[i].member) + " in its place");
}

// diagram_<label>.svg (and .dot) of each design's loop on the nominal plant of the case
// labelled `case_label` (the scenario's diagram_case), drawn from the same sim::Problem the
// members run (ensemble::MemberProblem; pipeline/diagram/).
void AddDesignDiagrams(JobOutput& out, const ensemble::PreparedEnsemble& e, const std::string& case_label,
                       const std::string& report_name) {
  const std::size_t c = ensemble::CaseIndex(e.plan, case_label);
  const ensemble::MemberPlant nominal = ensemble::NominalPlant(e.plan, e.plan.cases[c]);
  for (std::size_t d = 0; d < e.plan.designs.size(); ++d) {
    if (!e.designs[c][d].ok) continue;
    const std::string stem = scenario::DesignFileStem(e.plan.designs[d].label);
    AddLoopDiagram(out, ensemble::MemberProblem(e.plan, e.designs[c][d], nominal), report_name, stem);
  }
}

// The ensemble figures (ensemble_figures.h) as files, and their markdown.
std::string AddFigures(JobOutput& out, const scenario::Scenario& s, const ensemble::EnsemblePlan& plan,
                       const std::vector<CaseAggregate>& agg) {
  std::string md;
  for (const ensemble::EnsembleFigure& f : ensemble::EnsembleFigures(s.name, plan, agg)) {
    out.files.Add(f.stem + ".png", render::EncodePng(render::RenderFigure(f.spec)));
    out.files.Add(f.stem + ".csv", f.csv);
    out.figures.push_back(f.stem + ".png");
    md += "![" + f.stem + "](" + f.stem + ".png)\n\n";
  }
  return md;
}

// The declared speed choices (also in the resolved scenario), as phrases that table.md never
// contains: smc_repro diff masks provenance strings where they occur in table.md.
void AddSpeedChoices(JobOutput& out, const ensemble::EnsemblePlan& plan) {
  if (!plan.periscope) return;
  out.provenance["wave_loads"] = plan.periscope->vectorised_loads
                                     ? "members' wave loads by the vectorised kernels"
                                     : "members' wave loads by libm";
  out.provenance["sea_redraw"] = plan.periscope->sea_per_member && plan.periscope->phases_only
                                     ? "members' seas: phases redrawn, the case's frequencies"
                                     : "members' seas: every draw of the realisation";
}

}  // namespace

int DefaultEnsembleThreads() {
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw, 1u, 2u));
}

JobOutput AssembleEnsembleReport(const scenario::Scenario& s, const scenario::EnsembleSpec& spec,
                                 const ensemble::PreparedEnsemble& e,
                                 const std::vector<ensemble::MemberResult>& members) {
  const auto& plan = e.plan;
  CheckMembers(members, plan.members, s.file);
  JobOutput out;
  out.title = s.name + ": ensemble of " + std::to_string(plan.members) + " members";
  const std::vector<CaseAggregate> agg = ensemble::Aggregate(e, members, spec.within_required_fraction);
  const ensemble::EnsembleVerdicts verdicts = ensemble::JudgeAll(plan, spec.claims, spec.comparisons, agg, members);
  ensemble::EnsembleReportForms forms = ensemble::FormEnsembleReport(
      e, {s.file, spec.full_size_members, spec.within_required_fraction}, agg, verdicts, members);
  out.markdown = std::move(forms.markdown) + AddFigures(out, s, plan, agg);
  out.result["ensemble"] = std::move(forms.ensemble);
  AddSpeedChoices(out, plan);
  AddDesignDiagrams(out, e, spec.diagram_case, s.name);
  out.files.Add("table.csv", forms.csv);
  out.files.Add("members.jsonl", forms.members_jsonl);
  out.summary = forms.summary;
  return out;
}

std::uint64_t RunsPerMember(const ensemble::PreparedEnsemble& e) {
  return static_cast<std::uint64_t>(e.plan.cases.size() * e.plan.designs.size());
}

void AddEnsembleSpeed(JobOutput& out, std::uint64_t members_run, std::uint64_t runs_per_member,
                      double cpu_s, int threads, const std::string& none_computed_because) {
  const std::string sentence =
      ensemble::SpeedSentence(members_run, runs_per_member, cpu_s, threads, none_computed_because);
  const bool measured = members_run > 0 && cpu_s > 0.0;
  const double rate = measured ? static_cast<double>(members_run) / cpu_s : 0.0;
  out.provenance["members_per_second_per_core"] = measured ? nlohmann::json(rate) : nlohmann::json(nullptr);
  out.provenance["member_runs_per_second_per_core"] =
      measured ? nlohmann::json(rate * static_cast<double>(runs_per_member)) : nlohmann::json(nullptr);
  out.provenance["ensemble_speed"] = sentence;
  out.markdown += "\n" + sentence + "\n";
}

JobOutput RunEnsemble(const scenario::Scenario& s, const scenario::EnsembleSpec& parsed,
                      periscope::Session& session) {
  scenario::EnsembleSpec spec = parsed;
  ResolvePeriscopeEnsemble(s, spec, session);
  const ensemble::PreparedEnsemble e = ensemble::PrepareEnsemble(spec.plan);
  if (!e.ok()) {
    JobOutput out;
    out.title = s.name + ": ensemble not run";
    out.markdown = "A design could not be prepared on the nominal model: " + e.Failures() + "\n";
    out.summary = "not run: " + e.Failures();
    out.solver_failures = true;
    return out;
  }
  ensemble::WorkerCpu cpu;  // the members' own CPU time (reproduce runs two reports at once)
  // Members done and the time left on stderr (a live line on a terminal, else the quarters).
  TaskProgress progress(ProgressBoard::For(stderr), s.name, spec.plan.members, "members", 1.0, true);
  std::size_t done = 0;
  const auto members = ensemble::RunMembers(e, 0, spec.plan.members, DefaultEnsembleThreads(),
                                            [&](const ensemble::MemberResult&) {
                                              cpu.Mark();
                                              progress.Step(++done);
                                            });
  progress.Finish(std::to_string(done) + " members run");
  JobOutput out = AssembleEnsembleReport(s, spec, e, members);
  AddEnsembleSpeed(out, spec.plan.members, RunsPerMember(e), cpu.TotalSeconds(), cpu.Threads());
  return out;
}

}  // namespace smc::runner
