#pragma once
// A SessionStore (periscope/session_store.h) that passes every call to the one it wraps and
// counts, per kind of entry, the entries found there: the tests of the store-backed Session
// (tests/periscope/session_entries_test.cc, study_entries_test.cc) assert which entries another
// Session took back instead of computing them.
#include <atomic>
#include <string>

#include "pipeline/periscope/session_store.h"

namespace smc::test_support {

class CountingStore : public periscope::SessionStore {
 public:
  explicit CountingStore(const periscope::SessionStore& inner) : inner_(inner) {}

  bool Find(const std::string& k, periscope::CalibrationResult* o) const override {
    return Count(inner_.Find(k, o), &calibrations_);
  }
  bool Find(const std::string& k, periscope::SharedCalibrationResult* o) const override {
    return Count(inner_.Find(k, o), &shared_);
  }
  bool Find(const std::string& k, periscope::OptimisedDesign* o) const override {
    return Count(inner_.Find(k, o), &optima_);
  }
  bool Find(const std::string& k, periscope::DesignSpread* o) const override {
    return Count(inner_.Find(k, o), &spreads_);
  }
  bool Find(const std::string& k, periscope::ReplicateSearch* o) const override {
    return Count(inner_.Find(k, o), &searches_);
  }
  void Keep(const std::string& k, const periscope::CalibrationResult& v) const override { inner_.Keep(k, v); }
  void Keep(const std::string& k, const periscope::SharedCalibrationResult& v) const override {
    inner_.Keep(k, v);
  }
  void Keep(const std::string& k, const periscope::OptimisedDesign& v) const override { inner_.Keep(k, v); }
  void Keep(const std::string& k, const periscope::DesignSpread& v) const override { inner_.Keep(k, v); }
  void Keep(const std::string& k, const periscope::ReplicateSearch& v) const override { inner_.Keep(k, v); }

  // The entries found, per kind (calibrations per case and uncalibrated ones together).
  int calibrations() const { return calibrations_; }
  int shared() const { return shared_; }
  int optima() const { return optima_; }
  int spreads() const { return spreads_; }
  int searches() const { return searches_; }
  // Every entry found, of any kind.
  int found() const { return calibrations_ + shared_ + optima_ + spreads_ + searches_; }

 private:
  static bool Count(bool hit, std::atomic<int>* n) {
    if (hit) ++*n;
    return hit;
  }
  const periscope::SessionStore& inner_;
  mutable std::atomic<int> calibrations_{0}, shared_{0}, optima_{0}, spreads_{0}, searches_{0};
};

}  // namespace smc::test_support
