#pragma once
// The state shared by the report jobs of one `smc_repro reproduce` or `run` (pipeline/periscope/session.h):
// wave fields, calibrations, optimisations, realisation spreads and replicate studies, each
// computed once per session and shared by every job that needs it (Tables 15-18, Figures 34-39
// meet the same calibrated seas and optima). The command owns one Session and passes it down
// (runner/job.h RunJob); there is no process-wide cache.
//
// Every entry is keyed on the content it depends on: the model's numbers (ModelKey, never its
// file path), the case and its realisation, the design, the protocol, the target and the
// options (numbers to 17 digits). Two scenarios naming the same model under different paths
// share; a changed model is a different key. Each value is a pure function of its key, so what
// a job sees depends neither on the number of threads nor on which job asked first.
// Thread-safe: concurrent callers of one key wait for the first (opt::OnceCache). A returned
// reference lives as long as the Session.
#include <atomic>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "pipeline/optimise/once_cache.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/joint_calibration.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/periscope/replicates.h"
#include "pipeline/periscope/session_store.h"
#include "pipeline/periscope/sea_score.h"

namespace smc::periscope {

// What a report needs for one case: the calibrated sea and the optimum.
struct CaseOptimum {
  const CalibrationResult* calibration = nullptr;  // lives as long as the Session
  SeaCase sea;                                     // scales = calibration->scales
  const OptimisedDesign* optimum = nullptr;        // lives as long as the Session
};

// The Session's key of a realisation spread ("spread " + ModelKey, DesignKey, ProtocolKey, the
// objective and every member's CaseKey): Session::Spread's entry and its store key.
std::string SpreadKey(const SuboffModel& model, const std::vector<SeaCase>& members, const Design& design,
                      const Protocol& protocol, ObjectiveKind objective);

class Session {
 public:
  // The case's sea (scales as in `spec`) with its wave field, built with unit scales once per
  // (model, realisation) and shared.
  SeaCase Sea(const SuboffModel& model, const Case& spec);

  // Calibrate (calibration.h) once per CalibrationKey.
  const CalibrationResult& Calibration(const SuboffModel& model, const SeaCase& sea,
                                       const Design& initial, const Protocol& protocol,
                                       const CalibrationTarget& target,
                                       const CalibrationOptions& options);
  // CalibrateShared once per key (every member's CalibrationKey).
  const SharedCalibrationResult& SharedCalibration(const SuboffModel& model,
                                                   const std::vector<SharedCalibrationMember>& members,
                                                   const Protocol& protocol,
                                                   const CalibrationOptions& options);
  // Uncalibrated (mode none) once per CalibrationKey.
  const CalibrationResult& Uncalibrated(const SuboffModel& model, const SeaCase& sea,
                                        const Design& initial, const Protocol& protocol,
                                        const CalibrationTarget& target,
                                        const CalibrationOptions& options);
  // CalibrateJoint (joint_calibration.h) once per JointCalibrationKey.
  const CalibrationResult& JointCalibration(const SuboffModel& model, const SeaCase& sea,
                                            const std::vector<JointTarget>& targets,
                                            const Protocol& protocol,
                                            const CalibrationOptions& options,
                                            const JointOptions& joint);
  // The calibration of `c.mode` of the case of `sea` (for kShared, the peers' seas via Sea).
  const CalibrationResult& CalibrationOf(const SuboffModel& model, const SeaCase& sea,
                                         const CaseCalibration& c);

  // OptimiseDesign once per (ModelKey, OptimisationKey); setup.label is not in the key.
  const OptimisedDesign& Optimisation(const SuboffModel& model, const SeaCase& sea,
                                      const Design& initial, const OptimisationSetup& setup);

  // Sea, CalibrationOf, then Optimisation in the calibrated sea.
  CaseOptimum CalibrateAndOptimise(const SuboffModel& model, const Case& spec,
                                   const CaseCalibration& calibration, const Design& initial,
                                   const OptimisationSetup& setup);

  // The members of `sea` (EnsembleMembers of sea.spec, its scales kept), fields through Sea.
  std::vector<SeaCase> SpreadMembers(const SuboffModel& model, const SeaCase& sea,
                                     const SpreadOptions& options);
  // EvaluateSpread once per (model, members, design, protocol, objective).
  const DesignSpread& Spread(const SuboffModel& model, const std::vector<SeaCase>& members,
                             const Design& design, const Protocol& protocol, ObjectiveKind objective);

  // ScoreSea (sea_score.h) once per SeaScoreKey: the Table 15-18 reports of one sea share it.
  const SeaScore& Score(const SuboffModel& model, const SeaScoreSetup& setup,
                        const PrintedScoreValues& printed);

  // RunReplicateStudy (replicates.h) once per (model, case, setup, options).
  const ReplicateStudy& Replicates(const SuboffModel& model, const SeaCase& sea,
                                   const Design& initial, const OptimisationSetup& setup,
                                   const ReplicateOptions& options);

  // Saved replicate searches r >= 1 (keyed by ReplicateKey, replicates.h; read from the files of
  // `smc_repro replicates --shard`), which RunReplicate takes instead of searching again. With
  // `required`, a replicate r >= 1 that is not among them is an error (std::out_of_range naming
  // it): `smc_repro merge` recomputes no replicate search. Call before any job runs.
  void PreloadReplicates(std::map<std::string, ReplicateSearch> saved, bool required);
  // The saved search of `key`; nullopt when none was preloaded (and not `required`).
  std::optional<ReplicateSearch> PreloadedReplicate(const std::string& key) const;
  // How many preloaded searches RunReplicate has taken so far (for the merge's coverage check).
  std::size_t preloaded_replicates_used() const;

  // Calibrations (per case, shared, uncalibrated), optima, realisation spreads and replicate
  // searches r >= 1 (RunReplicate) are then looked up in `store` before they are computed, and
  // kept there after (session_store.h); nullptr, the default: in memory only. Not owned: it must
  // outlive the Session's use of it.
  void UseStore(const SessionStore* store) { store_.store(store); }
  // The store of UseStore, or nullptr.
  const SessionStore* store() const { return store_.load(); }

  // Entries computed (or being computed) so far, per kind (for tests).
  std::size_t wave_fields() const { return fields_.Size(); }
  std::size_t calibrations() const {
    return calibrations_.Size() + shared_calibrations_.Size() + uncalibrated_.Size() +
           joint_calibrations_.Size();
  }
  std::size_t optimisations() const { return optimisations_.Size(); }
  std::size_t spreads() const { return spreads_.Size(); }
  std::size_t replicate_studies() const { return replicates_.Size(); }

 private:
  opt::OnceCache<std::shared_ptr<const waves::WaveField>> fields_;
  opt::OnceCache<CalibrationResult> calibrations_;
  opt::OnceCache<SharedCalibrationResult> shared_calibrations_;
  opt::OnceCache<CalibrationResult> uncalibrated_;
  opt::OnceCache<CalibrationResult> joint_calibrations_;
  opt::OnceCache<OptimisedDesign> optimisations_;
  opt::OnceCache<DesignSpread> spreads_;
  opt::OnceCache<ReplicateStudy> replicates_;
  opt::OnceCache<SeaScore> scores_;
  std::map<std::string, ReplicateSearch> preloaded_;
  bool preloaded_required_ = false;
  mutable std::mutex preloaded_mutex_;
  mutable std::set<std::string> preloaded_used_;
  std::atomic<const SessionStore*> store_{nullptr};
};

}  // namespace smc::periscope
