#include "pipeline/scenario/sea_study_spec.h"

#include <set>

#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/common_spec.h"
#include "pipeline/scenario/periscope_spec.h"
#include "pipeline/scenario/scenario.h"
#include "pipeline/common/schema_yaml.h"

namespace smc::scenario {

periscope::SeaScoreSetup SeaScoreSetupOf(const SeaSpec& sea, int threads) {
  periscope::SeaScoreSetup s;
  s.cases = sea.cases;
  s.protocol = sea.calibration_protocol;
  s.spread = sea.score.options.spread;
  s.cross_validate = sea.score.options.cross_validate;
  s.approach = sea.score.approach;
  s.threads = threads;
  periscope::ScoredTable t15{15, periscope::ObjectiveKind::kRmsAboutMean, {}};
  periscope::ScoredTable t16{16, periscope::ObjectiveKind::kRmsAboutCommand, {}};
  periscope::ScoredTable t17{17, periscope::ObjectiveKind::kRmsAboutCommand, {}};
  for (const periscope::Case& c : sea.cases) {
    s.calibrations[c.name] = CaseCalibrationOf(sea, c.name);
    const auto it = sea.joint_targets.find(c.name);
    if (it == sea.joint_targets.end()) continue;
    for (const periscope::JointTarget& j : it->second)
      (j.table == 15 ? t15 : j.table == 16 ? t16 : t17).designs[c.name] = j.design;
  }
  s.tables = {t15, t16, t17};
  return s;
}

template <>
SeaStudySpec ParseSpec<SeaStudySpec>(const Scenario& header, YamlMap& root) {
  SeaStudySpec o;
  o.sea_from = RelativeToScenario(header.file, root.String("sea_from"));
  const OptimisationScenario t =
      LoadNamedScenario(o.sea_from, Kind::kOptimisation, root, "sea_from").Spec<OptimisationScenario>();
  if (t.table == 0) root.Fail("sea_from", "a table scenario (with 'table:'), not a figure");
  o.sea = t.sea;
  if (o.sea.joint_targets.empty())
    root.Fail("sea_from", "a sea whose calibration declares designs_table16 and designs_table17");
  std::vector<periscope::CalibrationMode> modes;
  for (const std::string& m : root.Strings("calibrations")) {
    if (m == "none") modes.push_back(periscope::CalibrationMode::kNone);
    else if (m == "shared") modes.push_back(periscope::CalibrationMode::kShared);
    else if (m == "per_case") modes.push_back(periscope::CalibrationMode::kPerCase);
    else if (m == "joint") modes.push_back(periscope::CalibrationMode::kJoint);
    else root.Fail("calibrations", "calibration modes from none, shared, per_case, joint, got '" + m + "'");
  }
  if (modes.empty()) root.Fail("calibrations", "at least one calibration mode");
  std::set<std::string> late;
  if (root.Has("added_after_scores"))
    for (const std::string& h : root.Strings("added_after_scores")) late.insert(h);
  YamlMap hs = root.Map("hypotheses");
  std::vector<std::string> names;
  for (const auto& kv : hs.node()) names.push_back(kv.first.Scalar());
  if (names.empty()) root.Fail("hypotheses", "at least the baseline, e.g. {baseline: {}}");
  for (const std::string& h : names) {
    // Each entry is the body of a `structure:` map (periscope::SeaStructure's schema).
    YamlMap m = hs.Map(h);
    periscope::SeaStructure st;
    schema::Read(m, &st);
    m.Finish();
    for (const periscope::CalibrationMode m : modes)
      o.candidates.push_back({h, st, m, late.count(h) == 0});
    late.erase(h);
  }
  if (!late.empty()) root.Fail("added_after_scores", "names of hypotheses listed under hypotheses");
  hs.Finish();
  YamlMap sc = root.Map("score");
  schema::Read(sc, &o.spread, {.required = {"realisations", "seed_stride"}});
  if (sc.Has("approach_from"))
    o.approach = LoadApproachScoreSetup(RelativeToScenario(header.file, sc.String("approach_from")),
                                        sc, "approach_from");
  sc.Finish();
  o.threads = root.Integer("threads");
  if (o.threads < 1 || o.threads > 64) root.Fail("threads", "an integer in [1, 64]");
  return o;
}

}  // namespace smc::scenario
