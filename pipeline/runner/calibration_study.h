#pragma once
// The committed calibration-mode studies (issue 11, items 6 and 7), cited by the shipped Table 18.
//
// A study folder (reports/studies/calibration_shared/, calibration_none/) is the output of
// `smc_repro reproduce` on scenarios/variants/calibration_<mode>/ plus study.json
// ({"commit": "...", ...}). Table 18 names them with `calibration_studies: [<folder>, ...]`; its
// report then gives, for every claim that compares cases (beam seas harder than head, sea state 4
// harder than 3), the verdict under its own calibration mode beside the verdict under each study's
// mode, labelled "from the committed study at commit X". The study's claims are judged with the
// same rules (compare::Table18Claims) on the published and reproduced RMS that its own run wrote
// into <folder>/table18/result.json: no simulation is run and nothing is copied from the
// reference file. A folder without study.json (a copy of the scenarios elsewhere) gives a
// sentence, not an error; a study.json or result.json not of that form is bad input naming it.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/common/input_error.h"
#include "pipeline/common/input_log.h"
#include "pipeline/compare/claims.h"
#include "pipeline/compare/table18_claims.h"
#include "pipeline/periscope/periscope_case.h"
#include "pipeline/report/markdown.h"

namespace smc::runner {

// The two rows of each law variant of Table 18 as keyed in result.json (`comparison.rows[].row`).
struct Table18RowPair {
  const char* name;          // basic | feedforward | integral (compare::VariantRows::name)
  const char* full_state;    // e.g. full_state
  const char* sliding_mode;  // e.g. basic_sliding_mode
};
inline const std::vector<Table18RowPair>& Table18RowPairs() {
  static const std::vector<Table18RowPair> pairs = {
      {"basic", "full_state", "basic_sliding_mode"},
      {"feedforward", "full_state_feedforward", "sliding_mode_disturbance_feedforward"},
      {"integral", "full_state_integral", "sliding_mode_integral"}};
  return pairs;
}

// A claim that compares two sea cases (table18_claims.h, item 2): the ones a per-case
// calibration can decide by its scales rather than by the seas.
inline bool IsCrossCaseClaim(const compare::Claim& c) {
  return c.counted && (c.what.rfind("beam seas harder than head", 0) == 0 ||
                       c.what.rfind("sea state 4 harder than 3", 0) == 0);
}

inline std::vector<compare::Claim> CrossCaseClaims(const std::vector<compare::Claim>& claims) {
  std::vector<compare::Claim> out;
  for (const compare::Claim& c : claims)
    if (IsCrossCaseClaim(c)) out.push_back(c);
  return out;
}

struct CalibrationStudy {
  std::string folder;  // as named by the scenario (resolved)
  bool present = false;
  std::string commit;            // study.json
  std::string calibration_mode;  // table18/result.json comparison.calibration_mode
  std::vector<compare::Claim> cross_case;
  compare::ClaimCount count;  // over cross_case, one realisation per case
};

namespace calibration_study_detail {
inline nlohmann::json ReadJson(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string(), "calibration_studies", 0, "a file of a committed calibration study");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  NoteInputRead(p.string(), text);  // a dependency of the report (result store)
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(p.string(), "calibration_studies", 0, std::string("valid JSON (") + e.what() + ")");
  }
}
inline double Num(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}
// One row of the study in one case, as the cross-case claims read it (RMS only).
inline compare::SchemeResult SchemeOf(const nlohmann::json& cell) {
  compare::SchemeResult s;
  s.published_rms_ft = Num(cell.at("published_rms_error_ft"));
  s.rms_ft = Num(cell.at("optimised").at("rms_error_ft"));
  if (cell.contains("realisation_spread")) s.realisations_rms_ft = Num(cell.at("realisation_spread").at("rms_error_ft_mean"));
  return s;
}
}  // namespace calibration_study_detail

// A case as the Table 18 claims read it: its name, sea state and heading (head or beam seas).
inline compare::SeaCase ClaimSeaCase(const periscope::Case& c) {
  std::optional<compare::Heading> heading;
  if (c.heading_deg == waves::kHeadSeasDeg) heading = compare::Heading::kHead;
  if (c.heading_deg == waves::kBeamSeasDeg) heading = compare::Heading::kBeam;
  return {c.name, c.sea_state, heading};
}

// The inputs of the claims from a Table 18 result.json (`comparison.rows`): the published and
// reproduced RMS of every row in every case, the cases by their names (periscope::CaseByName).
// Throws nlohmann::json exceptions when not of that form, std::invalid_argument for a case
// that is not one of the chapter's.
inline compare::Table18Results ClaimInputsFromResult(const nlohmann::json& result) {
  using calibration_study_detail::SchemeOf;
  const nlohmann::json& rows = result.at("comparison").at("rows");
  std::map<std::string, const nlohmann::json*> by_key;
  for (const auto& r : rows) by_key[r.at("row").get<std::string>()] = &r;
  compare::Table18Results in;
  for (const auto& [name, cell] : rows.at(0).at("cases").items())
    in.cases.push_back(ClaimSeaCase(periscope::CaseByName(name)));
  for (const Table18RowPair& p : Table18RowPairs()) {
    const auto f = by_key.find(p.full_state), m = by_key.find(p.sliding_mode);
    if (f == by_key.end() || m == by_key.end()) continue;
    compare::VariantRows v;
    v.name = p.name;
    v.full_state_label = p.full_state;
    v.sliding_mode_label = p.sliding_mode;
    for (const compare::SeaCase& c : in.cases) {
      v.full_state.push_back(SchemeOf(f->second->at("cases").at(c.name)));
      v.sliding_mode.push_back(SchemeOf(m->second->at("cases").at(c.name)));
    }
    in.variants.push_back(v);
  }
  return in;
}

// The study in `folder` (present = false, nothing read, when it has no study.json).
inline CalibrationStudy ReadCalibrationStudy(const std::string& folder) {
  namespace fs = std::filesystem;
  CalibrationStudy s;
  s.folder = folder;
  const fs::path meta = fs::path(folder) / "study.json";
  if (!fs::is_regular_file(meta)) return s;
  const fs::path result = fs::path(folder) / "table18" / "result.json";
  const nlohmann::json m = calibration_study_detail::ReadJson(meta);
  const nlohmann::json r = calibration_study_detail::ReadJson(result);
  try {
    s.commit = m.at("commit").get<std::string>();
    s.calibration_mode = r.at("comparison").at("calibration_mode").get<std::string>();
    s.cross_case = CrossCaseClaims(compare::Table18Claims(ClaimInputsFromResult(r)));
  } catch (const std::exception& e) {  // nlohmann::json's, or a case not of the chapter
    throw InputError((m.contains("commit") ? result : meta).string(), "calibration_studies", 0,
                     std::string("a calibration study: study.json with its commit, table18/result.json with "
                                 "comparison.calibration_mode and rows (") + e.what() + ")");
  }
  if (s.cross_case.empty())
    throw InputError(result.string(), "calibration_studies", 0, "a Table 18 with claims that compare cases");
  s.count = compare::CountClaims(s.cross_case, false);
  s.present = true;
  return s;
}

// "from the committed study at commit e7fec23de4d5 (`../reports/studies/calibration_shared`)"
inline std::string CalibrationStudyLabel(const CalibrationStudy& s) {
  return "from the committed study at commit " + s.commit.substr(0, 12) + " (`" + s.folder + "`)";
}

inline const compare::Claim* FindClaim(const std::vector<compare::Claim>& claims, const compare::Claim& like) {
  for (const compare::Claim& c : claims)
    if (c.what == like.what && c.where == like.where) return &c;
  return nullptr;
}

inline std::string ClaimCell(const compare::Claim* c) {
  if (!c) return "not in the study";
  const char* r = c->reproduced ? (*c->reproduced ? "yes" : "no") : "failed";
  return std::string(r) + ", " + compare::ToString(compare::JudgeClaim(c->thesis, c->reproduced));
}

// Table 18's section: each claim that compares cases under this report's calibration mode
// (`own_mode`, its claims `own`) and under each study's, with the counts; JSON of the same into
// *json. "" when no study is named.
inline std::string CalibrationStudiesSection(const std::vector<compare::Claim>& own, const std::string& own_mode,
                                             const std::vector<CalibrationStudy>& studies, nlohmann::json* json) {
  if (studies.empty()) return "";
  const std::vector<compare::Claim> mine = CrossCaseClaims(own);
  const compare::ClaimCount mine_count = compare::CountClaims(mine, false);
  std::ostringstream md;
  md << "\n### The claims that compare cases, by calibration mode (issue 11, item 6)\n\n"
        "A claim across cases (beam seas harder than head, sea state 4 harder than 3) compares the wave-force "
        "scales as much as the seas when each case has its own (`per_case`). Beside this report's verdicts "
        "(calibration `"
     << own_mode << "`), the same claims judged with the same rules on the optimised RMS that the committed "
                    "calibration studies wrote (their table18/result.json; one realisation per case, nothing "
                    "recomputed here). Cell: does the reproduction satisfy the claim, and does that agree with "
                    "the thesis.\n\n";
  std::vector<std::string> header = {"claim", "where", "thesis", "calibration `" + own_mode + "` (this report)"};
  for (const CalibrationStudy& s : studies)
    if (s.present) header.push_back("calibration `" + s.calibration_mode + "` (commit " + s.commit.substr(0, 12) + ")");
  report::Table t(header);
  for (const compare::Claim& c : mine) {
    std::vector<std::string> row = {c.what, c.where, c.thesis ? (*c.thesis ? "yes" : "no") : "not printed", ClaimCell(&c)};
    for (const CalibrationStudy& s : studies)
      if (s.present) row.push_back(ClaimCell(FindClaim(s.cross_case, c)));
    t.Row(row);
  }
  md << t.Markdown() << "\n- Claims that compare cases agreeing with the thesis: " << mine_count.agree << " of "
     << mine_count.total << " under `" << own_mode << "` (this report)";
  nlohmann::json j = {{"own", {{"calibration_mode", own_mode}, {"agree", mine_count.agree}, {"checked", mine_count.total}}},
                      {"studies", nlohmann::json::array()}};
  for (const CalibrationStudy& s : studies) {
    if (!s.present) continue;
    md << "; " << s.count.agree << " of " << s.count.total << " under `" << s.calibration_mode << "`, "
       << CalibrationStudyLabel(s);
    j["studies"].push_back({{"source", s.folder}, {"commit", s.commit}, {"calibration_mode", s.calibration_mode},
                            {"agree", s.count.agree}, {"checked", s.count.total}});
  }
  md << ".\n";
  for (const CalibrationStudy& s : studies)
    if (!s.present)
      md << "- The calibration study named by `calibration_studies` (`" << s.folder
         << "`) is not in this checkout: no verdict from it here.\n";
  md << "- Limits: the sea is rebuilt (Chapter III is not in the seed); under `none` the printed initial designs no "
        "longer land on their printed RMS, and under `per_case` the calibration meets its targets in one case of "
        "four; each verdict rests on one realisation per case.\n";
  *json = j;
  return md.str();
}

}  // namespace smc::runner
