// The committed full-size replicate study, read back (full_study.h).
#include "pipeline/studies/full_study.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>

#include "pipeline/common/input_error.h"
#include "pipeline/common/input_log.h"

namespace smc::studies {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadStudyJson(const fs::path& p, const std::string& key) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string(), key, 0, "a file of the committed full-size study (study.json, <table>/result.json)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  NoteInputRead(p.string(), text);  // a dependency of the report (result store)
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(p.string(), key, 0, std::string("valid JSON (") + e.what() + ")");
  }
}

double NumberOrNan(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

FullStudyProtocol ProtocolOf(const nlohmann::json& p) {
  FullStudyProtocol fp;
  const auto& ra = p.at("ratio");
  fp.n = ra.at("n").get<int>();
  fp.mean = NumberOrNan(ra.at("mean")), fp.sd = NumberOrNan(ra.at("sd")), fp.min = NumberOrNan(ra.at("min"));
  fp.p10 = NumberOrNan(ra.at("p10")), fp.p90 = NumberOrNan(ra.at("p90")), fp.max = NumberOrNan(ra.at("max"));
  fp.evaluations_mean = NumberOrNan(p.at("evaluations").at("mean"));
  fp.printed_percentile = NumberOrNan(p.at("printed_ratio_percentile"));
  fp.lies = p.at("printed_ratio_lies").get<std::string>();
  return fp;
}

FullStudyCase CaseOf(const nlohmann::json& c, const nlohmann::json& rep) {
  FullStudyCase fc;
  fc.case_name = c.at("case").get<std::string>();
  fc.optimiser = rep.at("optimiser").get<std::string>();
  fc.replicates = rep.at("replicates").get<int>();
  fc.printed_ratio = NumberOrNan(rep.at("printed_ratio"));
  for (const auto& [name, p] : rep.at("protocols").items()) fc.protocols[name] = ProtocolOf(p);
  const auto& v = rep.at("verdict");
  fc.verdict_protocol = v.at("protocol").get<std::string>();
  fc.verdict_percentile = NumberOrNan(v.at("percentile"));
  fc.verdict_words = v.at("words").get<std::string>();
  return fc;
}

// The cases of a table's result.json (`optimisation.cases`) into `s`.
void ReadCases(const nlohmann::json& r, FullStudy& s) {
  for (const auto& c : r.at("optimisation").at("cases")) {
    ++s.calibration.cases;
    s.calibration.met += c.at("calibration").at("converged").get<bool>();
    const auto& rep = c.at("replicates");
    if (rep.is_null()) continue;
    s.calibration_mode = c.value("calibration_mode", "");
    s.cases.push_back(CaseOf(c, rep));
  }
  if (const auto mode = periscope::CalibrationModeNamed(s.calibration_mode)) s.calibration.mode = *mode;
}

}  // namespace

const FullStudyCase* FullStudy::Find(const std::string& name) const {
  for (const auto& c : cases)
    if (c.case_name == name) return &c;
  return nullptr;
}

FullStudy ReadFullStudy(const std::string& folder, const std::string& table_name) {
  FullStudy s;
  s.folder = folder;
  const fs::path meta = fs::path(folder) / "study.json";
  const fs::path result = fs::path(folder) / table_name / "result.json";
  const nlohmann::json m = ReadStudyJson(meta, "replicates.full_study");
  const nlohmann::json r = ReadStudyJson(result, "replicates.full_study");
  try {
    s.commit = m.at("commit").get<std::string>();
    s.replicates = m.at("replicates").get<int>();
    ReadCases(r, s);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(result.string(), "replicates.full_study", 0,
                     std::string("a result.json of the full-size study with replicates per case (") + e.what() + ")");
  }
  if (s.cases.empty())
    throw InputError(result.string(), "replicates.full_study", 0, "a table of the full-size study with replicate searches");
  return s;
}

bool FullStudyPresent(const std::string& folder) {
  const fs::path meta = fs::path(folder) / "study.json";
  if (fs::is_regular_file(meta)) return true;
  NoteInputAbsent(meta.string());  // its later arrival changes the report (result store)
  return false;
}

std::optional<FullStudy> OptionalFullStudy(const std::string& folder, const std::string& table_name) {
  if (folder.empty() || !FullStudyPresent(folder)) return std::nullopt;
  return ReadFullStudy(folder, table_name);
}

bool VerdictDependsOnOptimiser(const std::vector<StudyCase>& per_optimiser) {
  std::string first;
  for (const StudyCase& s : per_optimiser) {
    if (!s.c) continue;
    if (first.empty()) first = s.c->verdict_protocol;
    else if (s.c->verdict_protocol != first) return true;
  }
  return false;
}

bool NoProtocolExplains(const std::vector<StudyCase>& per_optimiser) {
  int held = 0;
  for (const StudyCase& s : per_optimiser) {
    if (!s.c) return false;
    if (s.c->verdict_protocol != "none") return false;
    ++held;
  }
  return held > 0;
}

}  // namespace smc::studies
