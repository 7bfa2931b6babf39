// Kind sea_study (docs/sea_study.md): every candidate sea of Tables 15-18 scored on the
// printed initial designs of Tables 15-17 and Figure 35 and ranked by held-out prediction
// (periscope/sea_study.h computes; this file only writes the report).
#include <sstream>

#include "pipeline/common/number_text.h"
#include "pipeline/periscope/sea_study.h"
#include "pipeline/runner/job.h"
#include "pipeline/studies/sea_score_report.h"
#include "pipeline/scenario/sea_study_spec.h"

namespace smc::runner {
using studies::SeaScoreMarkdown;
using studies::SeaStudyCsv;
using studies::SeaStudyJson;
using studies::SeaStudyMarkdown;

JobOutput RunSeaStudy(const scenario::Scenario& s, const scenario::SeaStudySpec& spec,
                      periscope::Session& session) {
  JobOutput out;
  periscope::SeaStudySetup setup;
  setup.base = scenario::SeaScoreSetupOf(spec.sea, spec.threads);
  setup.base.spread = spec.spread;
  setup.base.approach = spec.approach;
  setup.candidates = spec.candidates;
  std::vector<std::string> names;
  for (const periscope::Case& c : spec.sea.cases) names.push_back(c.name);
  const periscope::PrintedScoreValues printed = periscope::PrintedScoreValuesFrom(s.reference(), names);
  const periscope::SeaStudy study = periscope::RunSeaStudy(s.model, session, setup, printed);
  out.title = "Sea study: which sea of Tables 15-18 predicts best out of sample";
  std::ostringstream md;
  md << "The sea, its cases, designs and calibration inputs are those of `" << spec.sea_from
     << "`; each candidate sets the structure (docs/sea_study.md, hypotheses H1-H7) and the "
        "calibration. Every design also runs in "
     << spec.spread.realisations << " realisations of its case's sea (seeds s + "
     << spec.spread.seed_stride << " j).\n\n";
  md << SeaStudyMarkdown(study) << "\n";
  const periscope::RankedSea& best = study.seas.front();
  md << "**Chosen:** " << best.candidate.Label() << " (structure `" << best.candidate.structure.Describe()
     << "`); its own held-out score and cells:\n\n" << SeaScoreMarkdown(best.score, true);
  out.markdown = md.str();
  out.result["sea_study"] = SeaStudyJson(study);
  out.provenance["sea_study_cpu_s"] = study.cpu_s;
  out.files.Add("table.csv", SeaStudyCsv(study));
  out.summary = std::to_string(study.tried) + " candidate seas; chosen " + best.candidate.Label() +
                ", held-out RMS factor T16-17 " + Fixed(best.ranking_factor, 2);
  return out;
}

}  // namespace smc::runner
