// Report form of the committed calibration-mode studies (calibration_study.h).
#include "pipeline/studies/calibration_study_report.h"

#include <sstream>

#include "pipeline/report/markdown.h"

namespace smc::studies {
namespace {

// "from the committed study at commit e7fec23de4d5 (`../reports/studies/calibration_shared`)"
std::string CalibrationStudyLabel(const CalibrationStudy& s) {
  return "from the committed study at commit " + s.commit.substr(0, 12) + " (`" + s.folder + "`)";
}

std::string ClaimCell(const compare::Claim* c) {
  if (!c) return "not in the study";
  const char* r = c->reproduced ? (*c->reproduced ? "yes" : "no") : "failed";
  return std::string(r) + ", " + compare::ToString(compare::JudgeClaim(c->thesis, c->reproduced));
}

report::Table CrossCaseTable(const std::vector<compare::Claim>& mine, const std::string& own_mode,
                             const std::vector<CalibrationStudy>& studies) {
  std::vector<std::string> header = {"claim", "where", "thesis",
                                     "calibration `" + own_mode + "` (this report)"};
  for (const CalibrationStudy& s : studies)
    if (s.present)
      header.push_back("calibration `" + s.calibration_mode + "` (commit " +
                       s.commit.substr(0, 12) + ")");
  report::Table t(header);
  for (const compare::Claim& c : mine) {
    std::vector<std::string> row = {
        c.what, c.where, c.thesis ? (*c.thesis ? "yes" : "no") : "not printed", ClaimCell(&c)};
    for (const CalibrationStudy& s : studies)
      if (s.present) row.push_back(ClaimCell(studies::FindClaim(s.cross_case, c)));
    t.Row(row);
  }
  return t;
}

// "- Limits: ...; under `per_case` the calibration meets its targets in <k> case(s) of <n>, under
// `shared` ...; each verdict rests on one realisation per case."
std::string LimitsLine(const periscope::CalibrationCount& own,
                       const std::vector<CalibrationStudy>& studies) {
  std::string line = "- Limits: the sea is rebuilt (Chapter III is not in the seed); under `" +
                     std::string(periscope::ToString(own.mode)) + "` (this report) " +
                     periscope::CalibrationCountWords(own);
  for (const CalibrationStudy& s : studies)
    if (s.present)
      line +=
          ", under `" + s.calibration_mode + "` " + periscope::CalibrationCountWords(s.calibration);
  return line + "; each verdict rests on one realisation per case.\n";
}

}  // namespace

std::string CalibrationStudiesSection(const std::vector<compare::Claim>& own,
                                      const periscope::CalibrationCount& own_calibration,
                                      const std::vector<CalibrationStudy>& studies,
                                      nlohmann::json* json, int own_all_agree,
                                      int own_all_checked) {
  if (studies.empty()) return "";
  const std::string own_mode = periscope::ToString(own_calibration.mode);
  const std::vector<compare::Claim> mine = CrossCaseClaims(own);
  const compare::ClaimCount mine_count = compare::CountClaims(mine, false);
  std::ostringstream md;
  md << "\n### The claims that compare cases, by calibration mode\n\n"
        "A claim across cases (beam seas harder than head, sea state 4 harder than 3) compares the "
        "wave-force "
        "scales as much as the seas when each case has its own (`per_case`). Beside this report's "
        "verdicts "
        "(calibration `"
     << own_mode
     << "`), the same claims judged with the same rules on the optimised RMS that the committed "
        "calibration studies wrote (their table18/result.json; one realisation per case, nothing "
        "recomputed here). Cell: does the reproduction satisfy the claim, and does that agree with "
        "the thesis.\n\n";
  md << CrossCaseTable(mine, own_mode, studies).Markdown()
     << "\n- Claims that compare cases agreeing with the thesis: " << mine_count.agree << " of "
     << mine_count.total << " under `" << own_mode << "` (this report)";
  nlohmann::json j = {{"own",
                       {{"calibration_mode", own_mode},
                        {"agree", mine_count.agree},
                        {"checked", mine_count.total}}},
                      {"studies", nlohmann::json::array()}};
  for (const CalibrationStudy& s : studies) {
    if (!s.present) continue;
    md << "; " << s.count.agree << " of " << s.count.total << " under `" << s.calibration_mode
       << "`, " << CalibrationStudyLabel(s);
    nlohmann::json js = {{"source", s.folder},
                         {"commit", s.commit},
                         {"calibration_mode", s.calibration_mode},
                         {"agree", s.count.agree},
                         {"checked", s.count.total}};
    if (own_all_checked >
        0) {  // issue 20 (a sea with a score): its structure and every claim check
      js["structure"] = s.structure;
      js["all_agree"] = s.all_agree;
      js["all_checked"] = s.all_checked;
    }
    j["studies"].push_back(std::move(js));
  }
  md << ".\n";
  // Issue 20: every claim check, not only those across cases, in this sea and in each study's
  // (only when the caller gives its own count: a sea with a held-out score).
  if (own_all_checked > 0) {
    md << "- All claim checks agreeing with the thesis (one realisation per case): "
       << own_all_agree << " of " << own_all_checked << " in this report's sea (calibration `"
       << own_mode << "`)";
    j["own"]["all_agree"] = own_all_agree;
    j["own"]["all_checked"] = own_all_checked;
    for (const CalibrationStudy& s : studies)
      if (s.present && s.all_checked > 0)
        md << "; " << s.all_agree << " of " << s.all_checked << " under calibration `"
           << s.calibration_mode << "`, structure `" << s.structure << "` ("
           << CalibrationStudyLabel(s) << ")";
    md << ".\n";
  }
  for (const CalibrationStudy& s : studies)
    if (!s.present)
      md << "- The calibration study named by `calibration_studies` (`" << s.folder
         << "`) is not in this checkout: no verdict from it here.\n";
  md << LimitsLine(own_calibration, studies);
  *json = j;
  return md.str();
}

}  // namespace smc::studies
