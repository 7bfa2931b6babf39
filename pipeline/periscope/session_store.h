#pragma once
// Where a Session (session.h) may keep its entries beyond one process: an interface the
// Session consults before computing an entry and fills after, implemented by the result store
// (pipeline/periscope/session_entries.h, docs/result_store.md). The periscope stage does not know
// the store (the implementation is a library of its own, smc_periscope_store): the runner hands
// one in (Session::UseStore). Without one the Session is purely in
// memory (--no-store, SMC_NO_STORE=1, make check).
//
// `key` is the Session's content key of the entry, prefixed by its kind ("calibration ",
// "uncalibrated ", "shared ", "optimum ", "spread ", "replicate "): the model's numbers, the case, the design, the
// protocol, the target and the options, numbers to 17 digits. The implementation adds the
// identity of the code and libraries. An entry that cannot be used (torn, another shape, another
// key) is said on stderr by the implementation and Find returns false: it is recomputed, and
// Keep replaces it. Keep never fails a run (a store that cannot be written says so and the run
// goes on). Thread-safe: Sessions call it from concurrent jobs.
#include <string>

#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/periscope/replicates.h"

namespace smc::periscope {

class SessionStore {
 public:
  virtual ~SessionStore() = default;
  // True with `*out` set when a usable entry of `key` is stored.
  virtual bool Find(const std::string& key, CalibrationResult* out) const = 0;
  virtual bool Find(const std::string& key, SharedCalibrationResult* out) const = 0;
  virtual bool Find(const std::string& key, OptimisedDesign* out) const = 0;
  virtual bool Find(const std::string& key, DesignSpread* out) const = 0;     // Session::Spread
  virtual bool Find(const std::string& key, ReplicateSearch* out) const = 0;  // RunReplicate, r >= 1
  virtual void Keep(const std::string& key, const CalibrationResult& value) const = 0;
  virtual void Keep(const std::string& key, const SharedCalibrationResult& value) const = 0;
  virtual void Keep(const std::string& key, const OptimisedDesign& value) const = 0;
  virtual void Keep(const std::string& key, const DesignSpread& value) const = 0;
  virtual void Keep(const std::string& key, const ReplicateSearch& value) const = 0;
};

// The entry of `key` from `store` when it holds a usable one, otherwise `compute()` (kept in
// `store` after). `store` may be nullptr: then simply `compute()`.
template <class T, class Compute>
T StoredOr(const SessionStore* store, const std::string& key, const Compute& compute) {
  T value;
  if (store && store->Find(key, &value)) return value;
  value = compute();
  if (store) store->Keep(key, value);
  return value;
}

}  // namespace smc::periscope
