#pragma once
// CPU time spent by the threads that ran an ensemble's members (docs/robustness.md: members per
// second per core). Process time is not that measure: `smc_repro reproduce` runs two reports
// at once in one process. Mark() is called by each worker after each member (RunMembers'
// `done` callback, already serialised); the total is, per thread, its CPU time at its last
// mark, less for the constructing thread (which runs the members itself on one thread) its
// CPU time at construction. A timing: it goes into a report's provenance only.
#include <map>
#include <thread>

namespace smc::ensemble {

class WorkerCpu {
 public:
  WorkerCpu();
  void Mark();  // not thread-safe: call under the caller's lock
  double TotalSeconds() const;
  int Threads() const { return static_cast<int>(last_s_.size()); }

 private:
  std::thread::id owner_;
  double owner_start_s_ = 0.0;
  std::map<std::thread::id, double> last_s_;
};

}  // namespace smc::ensemble
