// The committed calibration-mode studies, read back (calibration_study.h).
#include "pipeline/studies/calibration_study.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "pipeline/common/input_error.h"
#include "pipeline/common/input_log.h"

namespace smc::studies {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadCalibrationJson(const fs::path& p) {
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

double CellNumber(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// One row of the study in one case, as the cross-case claims read it (RMS only).
compare::SchemeResult SchemeOf(const nlohmann::json& cell) {
  compare::SchemeResult s;
  s.published_rms_ft = CellNumber(cell.at("published_rms_error_ft"));
  s.rms_ft = CellNumber(cell.at("optimised").at("rms_error_ft"));
  if (cell.contains("realisation_spread"))
    s.realisations_rms_ft = CellNumber(cell.at("realisation_spread").at("rms_error_ft_mean"));
  return s;
}

// Over the cases of the first row (every row of a case shares its calibrated sea).
periscope::CalibrationCount CalibrationCountOf(const nlohmann::json& result, const std::string& mode) {
  periscope::CalibrationCount count;
  if (const auto m = periscope::CalibrationModeNamed(mode)) count.mode = *m;
  for (const auto& [name, cell] : result.at("comparison").at("rows").at(0).at("cases").items()) {
    ++count.cases;
    count.met += cell.at("calibration_converged").get<bool>();
  }
  return count;
}

}  // namespace

const std::vector<Table18RowPair>& Table18RowPairs() {
  static const std::vector<Table18RowPair> pairs = {
      {"basic", "full_state", "basic_sliding_mode"},
      {"feedforward", "full_state_feedforward", "sliding_mode_disturbance_feedforward"},
      {"integral", "full_state_integral", "sliding_mode_integral"}};
  return pairs;
}

bool IsCrossCaseClaim(const compare::Claim& c) { return c.counted && compare::ComparesCases(c.kind); }

std::vector<compare::Claim> CrossCaseClaims(const std::vector<compare::Claim>& claims) {
  std::vector<compare::Claim> out;
  for (const compare::Claim& c : claims)
    if (IsCrossCaseClaim(c)) out.push_back(c);
  return out;
}

compare::SeaCase ClaimSeaCase(const periscope::Case& c) {
  std::optional<compare::Heading> heading;
  if (c.heading_deg == waves::kHeadSeasDeg) heading = compare::Heading::kHead;
  if (c.heading_deg == waves::kBeamSeasDeg) heading = compare::Heading::kBeam;
  return {c.name, c.sea_state, heading};
}

compare::Table18Results ClaimInputsFromResult(const nlohmann::json& result) {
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

CalibrationStudy ReadCalibrationStudy(const std::string& folder) {
  CalibrationStudy s;
  s.folder = folder;
  const fs::path meta = fs::path(folder) / "study.json";
  if (!fs::is_regular_file(meta)) {
    NoteInputAbsent(meta.string());  // its later arrival changes the report (result store)
    return s;
  }
  const fs::path result = fs::path(folder) / "table18" / "result.json";
  const nlohmann::json m = ReadCalibrationJson(meta);
  const nlohmann::json r = ReadCalibrationJson(result);
  try {
    s.commit = m.at("commit").get<std::string>();
    s.calibration_mode = r.at("comparison").at("calibration_mode").get<std::string>();
    s.calibration = CalibrationCountOf(r, s.calibration_mode);
    s.cross_case = CrossCaseClaims(compare::Table18Claims(ClaimInputsFromResult(r)));
    s.all_agree = r.at("comparison").value("claims_agree", 0);  // 0 of 0: a study that wrote no count
    s.all_checked = r.at("comparison").value("claims_checked", 0);
    if (r.at("comparison").contains("sea_structure"))
      s.structure = r.at("comparison").at("sea_structure").get<std::string>();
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

const compare::Claim* FindClaim(const std::vector<compare::Claim>& claims, const compare::Claim& like) {
  for (const compare::Claim& c : claims)
    if (c.what == like.what && c.where == like.where) return &c;
  return nullptr;
}

}  // namespace smc::studies
