#include "pipeline/periscope/session.h"

#include <stdexcept>

namespace smc::periscope {
SeaCase Session::Sea(const SuboffModel& model, const Case& spec) {
  Case unit = spec;
  unit.scales = WaveScales{};
  const std::string key = "field " + ModelKey(model) + " " + CaseKey(SeaCase{unit, nullptr});
  return SeaCase{spec, fields_.Get(key, [&] { return BuildWaveField(model, unit); })};
}

const CalibrationResult& Session::Calibration(const SuboffModel& model, const SeaCase& sea,
                                              const Design& initial, const Protocol& protocol,
                                              const CalibrationTarget& target,
                                              const CalibrationOptions& options) {
  const std::string key = CalibrationKey(model, sea, initial, protocol, target, options);
  return calibrations_.Get(key, [&] {
    return StoredOr<CalibrationResult>(store_.load(), "calibration " + key, [&] {
      return Calibrate(model, sea, initial, protocol, target, options);
    });
  });
}

const SharedCalibrationResult& Session::SharedCalibration(
    const SuboffModel& model, const std::vector<SharedCalibrationMember>& members,
    const Protocol& protocol, const CalibrationOptions& options) {
  std::string key = "shared";
  for (const auto& m : members)
    key += " | " + CalibrationKey(model, m.sea, m.design, protocol, m.target, options);
  return shared_calibrations_.Get(key, [&] {
    return StoredOr<SharedCalibrationResult>(store_.load(), key, [&] {
      return CalibrateShared(model, members, protocol, options);
    });
  });
}

const CalibrationResult& Session::Uncalibrated(const SuboffModel& model, const SeaCase& sea,
                                               const Design& initial, const Protocol& protocol,
                                               const CalibrationTarget& target,
                                               const CalibrationOptions& options) {
  const std::string key = CalibrationKey(model, sea, initial, protocol, target, options);
  return uncalibrated_.Get(key, [&] {
    return StoredOr<CalibrationResult>(store_.load(), "uncalibrated " + key, [&] {
      return periscope::Uncalibrated(model, sea, initial, protocol, target, options);
    });
  });
}

const CalibrationResult& Session::JointCalibration(const SuboffModel& model, const SeaCase& sea,
                                                   const std::vector<JointTarget>& targets,
                                                   const Protocol& protocol,
                                                   const CalibrationOptions& options,
                                                   const JointOptions& joint) {
  return joint_calibrations_.Get(JointCalibrationKey(model, sea, targets, protocol, options, joint), [&] {
    return CalibrateJoint(model, sea, targets, protocol, options, joint);
  });
}

const CalibrationResult& Session::CalibrationOf(const SuboffModel& model, const SeaCase& sea,
                                                const CaseCalibration& c) {
  if (c.mode == CalibrationMode::kNone)
    return Uncalibrated(model, sea, c.design, c.protocol, c.target, c.options);
  if (c.mode == CalibrationMode::kPerCase)
    return Calibration(model, sea, c.design, c.protocol, c.target, c.options);
  if (c.mode == CalibrationMode::kJoint) {
    if (c.joint_targets.empty())
      throw std::invalid_argument("Session::CalibrationOf: case " + sea.spec.name +
                                  " has calibration mode joint but no joint targets.");
    return JointCalibration(model, sea, c.joint_targets, c.protocol, c.options, c.joint_options);
  }
  std::vector<SharedCalibrationMember> members;
  for (const CalibrationPeer& p : c.peers) members.push_back({Sea(model, p.spec), p.design, p.target});
  const SharedCalibrationResult& shared = SharedCalibration(model, members, c.protocol, c.options);
  for (const CalibrationResult& r : shared.cases)
    if (r.case_name == sea.spec.name) return r;
  throw std::invalid_argument("Session::CalibrationOf: case " + sea.spec.name +
                              " is not among the peers of its shared calibration.");
}

const OptimisedDesign& Session::Optimisation(const SuboffModel& model, const SeaCase& sea,
                                             const Design& initial, const OptimisationSetup& setup) {
  const std::string key = ModelKey(model) + "; " + OptimisationKey(sea, initial, setup);
  return optimisations_.Get(key, [&] {
    return StoredOr<OptimisedDesign>(store_.load(), "optimum " + key,
                                     [&] { return OptimiseDesign(model, sea, initial, setup); });
  });
}

CaseOptimum Session::CalibrateAndOptimise(const SuboffModel& model, const Case& spec,
                                          const CaseCalibration& c, const Design& initial,
                                          const OptimisationSetup& setup) {
  CaseOptimum out;
  out.sea = Sea(model, spec);
  out.calibration = &CalibrationOf(model, out.sea, c);
  out.sea.spec.scales = out.calibration->scales;
  out.optimum = &Optimisation(model, out.sea, initial, setup);
  return out;
}

std::vector<SeaCase> Session::SpreadMembers(const SuboffModel& model, const SeaCase& sea,
                                            const SpreadOptions& options) {
  std::vector<SeaCase> out;
  for (const Case& m : EnsembleMembers(sea.spec, options)) out.push_back(Sea(model, m));
  return out;
}

std::string SpreadKey(const SuboffModel& model, const std::vector<SeaCase>& members, const Design& design,
                      const Protocol& protocol, ObjectiveKind objective) {
  std::string key = "spread " + ModelKey(model) + " " + DesignKey(design) + " " + ProtocolKey(protocol) + " " +
                    ToString(objective);
  for (const SeaCase& m : members) key += " " + CaseKey(m);
  return key;
}

const DesignSpread& Session::Spread(const SuboffModel& model, const std::vector<SeaCase>& members,
                                    const Design& design, const Protocol& protocol,
                                    ObjectiveKind objective) {
  const std::string key = SpreadKey(model, members, design, protocol, objective);
  return spreads_.Get(key, [&] {
    return StoredOr<DesignSpread>(store_.load(), key,
                                  [&] { return EvaluateSpread(model, members, design, protocol, objective); });
  });
}

const SeaScore& Session::Score(const SuboffModel& model, const SeaScoreSetup& setup,
                               const PrintedScoreValues& printed) {
  return scores_.Get(SeaScoreKey(model, setup, printed),
                     [&] { return ScoreSea(model, *this, setup, printed); });
}

const ReplicateStudy& Session::Replicates(const SuboffModel& model, const SeaCase& sea,
                                          const Design& initial, const OptimisationSetup& setup,
                                          const ReplicateOptions& options) {
  OptimisationSetup keyed = setup;
  keyed.sea_per_evaluation = SeaPerEvaluation::kFixed;  // the protocols are in the options
  const std::string key = "replicates " + ModelKey(model) + "; " + OptimisationKey(sea, initial, keyed) +
                          " " + ReplicateOptionsKey(options);
  return replicates_.Get(key, [&] { return RunReplicateStudy(model, sea, initial, setup, options, *this); });
}

void Session::PreloadReplicates(std::map<std::string, ReplicateSearch> saved, bool required) {
  const std::lock_guard<std::mutex> lock(preloaded_mutex_);
  preloaded_ = std::move(saved);
  preloaded_required_ = required;
  preloaded_used_.clear();
}

std::optional<ReplicateSearch> Session::PreloadedReplicate(const std::string& key) const {
  const std::lock_guard<std::mutex> lock(preloaded_mutex_);
  const auto it = preloaded_.find(key);
  if (it == preloaded_.end()) {
    if (preloaded_required_)
      throw std::out_of_range("no saved replicate search for " + key.substr(0, key.find(';')) +
                              " of this case and protocol (the shard files do not cover it): " + key);
    return std::nullopt;
  }
  preloaded_used_.insert(key);
  return it->second;
}

std::size_t Session::preloaded_replicates_used() const {
  const std::lock_guard<std::mutex> lock(preloaded_mutex_);
  return preloaded_used_.size();
}

}  // namespace smc::periscope
