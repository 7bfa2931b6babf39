#include "pipeline/runner/job.h"

#include <chrono>
#include <ctime>
#include <nlohmann/json.hpp>

#include "pipeline/common/one_line.h"
#include "pipeline/periscope/sea_score.h"
#include "pipeline/studies/sea_score_report.h"

namespace smc::runner {
namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

JobOutput RunKind(const scenario::Scenario& s, periscope::Session& session) {
  using namespace scenario;
  return std::visit(
      Overloaded{
          [&](const SteadyStateSpec& spec) { return RunSteadyState(s, spec); },
          [&](const ControlLawsSpec& spec) { return RunControlLaws(s, spec); },
          [&](const AuditSpec& spec) { return RunGainAudit(s, spec); },
          [&](const SimulationSpec& spec) { return RunSimulation(s, spec); },
          [&](const ApproachScenario& spec) { return RunApproach(s, spec, session); },
          [&](const OptimisationScenario& spec) { return RunOptimisation(s, spec, session); },
          [&](const SummaryScenario& spec) { return RunComparisonSummary(s, spec, session); },
          [&](const EnsembleSpec& spec) { return RunEnsemble(s, spec, session); },
          [&](const DiagramSpec& spec) { return RunBlockDiagram(s, spec, session); },
          [&](const SeaStudySpec& spec) { return RunSeaStudy(s, spec, session); },
      },
      s.spec);
}

}  // namespace

std::string ReportHeader(const scenario::Scenario& s, const std::string& title,
                         const report::Provenance& p) {
  std::string md = "# " + title + "\n\n" + s.description + "\n\n";
  md += "Scenario `" + s.file + "` (kind `" + scenario::ToString(s.kind()) + "`), model `" + s.model_file + "`";
  if (!s.reference_file.empty()) md += ", published numbers from `" + s.reference_file + "`";
  md += ". Revision " + p.git_revision + ", " + p.started_utc + ", host " + p.host +
        "; the resolved scenario and library versions are in result.json.\n\n";
  return md;
}

JobOutput RunJob(const scenario::Scenario& s) {
  periscope::Session session;
  return RunJob(s, session);
}

JobOutput RunJob(const scenario::Scenario& s, periscope::Session& session) {
  report::Provenance prov = report::CollectProvenance();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  JobOutput out = RunKind(s, session);
  prov.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  prov.process_time_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  // No addresses anywhere (one_line.h): two runs of the same failing scenario give the same
  // report apart from provenance; the index gets one line.
  RemoveAddresses(out.result);
  out.markdown = WithoutAddresses(out.markdown);
  out.title = AsOneLine(out.title);
  out.summary = AsOneLine(out.summary);
  nlohmann::json result = out.result;
  result["scenario"] = s.resolved();
  result["provenance"] = report::ToJson(prov);
  result["provenance"].update(out.provenance);
  result["summary"] = {{"cells_compared", out.cells_compared},
                       {"cells_outside_tolerance", out.cells_exceeding},
                       {"solver_failures", out.solver_failures},
                       {"not_converged", out.not_converged},
                       {"text", out.summary}};
  out.files.Add("table.md", ReportHeader(s, out.title, prov) + out.markdown);
  out.files.Add("result.json", result.dump(2) + "\n");
  return out;
}

std::string SeaScoreSection(const scenario::Scenario& s, const scenario::SeaSpec& sea, int threads, bool cells,
                            periscope::Session& session, JobOutput& out) {
  if (!sea.score.present || sea.joint_targets.empty()) return "";
  std::vector<std::string> names;
  for (const periscope::Case& c : sea.cases) names.push_back(c.name);
  const periscope::SeaScore& score = session.Score(s.model, scenario::SeaScoreSetupOf(sea, threads),
                                                   periscope::PrintedScoreValuesFrom(s.reference(), names));
  out.result["sea_score"] = studies::SeaScoreJson(score);
  return studies::SeaScoreMarkdown(score, cells);
}

}  // namespace smc::runner
