#pragma once
// The Session's entries in the result store (periscope/session_store.h, docs/result_store.md):
// calibrations, optima, realisation spreads and replicate searches computed by one process are
// taken back by the next, so a report that is recomputed (its scenario changed) still reuses
// every one of them whose inputs did not change. The runner's ReportStore (runner/report_store.h)
// hands one to the Session of the jobs it computes. A library of its own, smc_periscope_store
// (CMakeLists.txt): the stage itself (smc_periscope) does not link the store.
//
// The store key of an entry is store::ResultKey("session-entry", {the Session's key}) (store/
// result_key.h): SHA-256 of the code identity (the binary's build id), the libraries and the
// Session's content key. The payload is "smc-session-entry 1\n", the Session's key in full (its
// length, then the text), and the value as JSON (session_codec.h). Read back, the heading and the key must be exactly this
// entry's and the value must decode; otherwise a sentence on stderr says why and the value is
// recomputed (and the new one replaces the entry).
#include <string>

#include "pipeline/periscope/session_store.h"
#include "pipeline/store/store.h"

namespace smc::periscope {

class SessionEntries : public SessionStore {
 public:
  explicit SessionEntries(store::Store store) : store_(std::move(store)) {}

  bool Find(const std::string& key, CalibrationResult* out) const override;
  bool Find(const std::string& key, SharedCalibrationResult* out) const override;
  bool Find(const std::string& key, OptimisedDesign* out) const override;
  bool Find(const std::string& key, DesignSpread* out) const override;
  bool Find(const std::string& key, ReplicateSearch* out) const override;
  void Keep(const std::string& key, const CalibrationResult& value) const override;
  void Keep(const std::string& key, const SharedCalibrationResult& value) const override;
  void Keep(const std::string& key, const OptimisedDesign& value) const override;
  void Keep(const std::string& key, const DesignSpread& value) const override;
  void Keep(const std::string& key, const ReplicateSearch& value) const override;

  // The store key of the Session's `key` (for tests: they corrupt an entry).
  static std::string StoreKey(const std::string& key);
  // The value text stored for `key`, checked (heading, key); nullopt when none or unusable
  // (said on stderr).
  std::optional<std::string> ValueText(const std::string& key) const;
  // Stores `value_text` under `key` (a failed write is said on stderr; the run goes on).
  void Put(const std::string& key, const std::string& value_text) const;

 private:
  store::Store store_;
};

}  // namespace smc::periscope
