// A shard's members run on local threads (shard_run.h).
#include "pipeline/ensemble/shard_run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>

#include "pipeline/common/parallel_map.h"

namespace smc::ensemble {
namespace {
namespace run_forms {  // (a unity batch shares one anonymous namespace)

// "members 120/1000 (12 %), 3.1 s elapsed, about 22 s left", at most once a second and at
// the end.
class Progress {
 public:
  Progress(std::uint64_t total, std::string prefix, bool quiet)
      : total_(total), prefix_(std::move(prefix)), quiet_(quiet),
        start_(std::chrono::steady_clock::now()) {}
  void Done() {
    ++done_;
    if (quiet_ || total_ == 0) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (t - last_print_s_ < 1.0 && done_ != total_) return;
    last_print_s_ = t;
    const double left = t / double(done_) * double(total_ - done_);
    std::fprintf(stderr, "%smembers %llu/%llu (%.0f %%), %.1f s elapsed, about %.0f s left\n",
                 prefix_.c_str(), static_cast<unsigned long long>(done_),
                 static_cast<unsigned long long>(total_), 100.0 * double(done_) / double(total_), t, left);
  }

 private:
  std::uint64_t total_, done_ = 0;
  std::string prefix_;
  bool quiet_;
  std::chrono::steady_clock::time_point start_;
  double last_print_s_ = 0.0;
};

}  // namespace run_forms
}  // namespace

std::vector<MemberResult> RunRange(const PreparedEnsemble& e, ShardRange range,
                                   std::vector<MemberResult> done, int threads,
                                   MembersWriter* writer, const std::string& prefix,
                                   bool quiet) {
  std::vector<bool> have(range.last - range.first, false);
  for (const MemberResult& m : done)
    if (m.member >= range.first && m.member < range.last) have[m.member - range.first] = true;
  std::vector<std::uint64_t> todo;
  for (std::uint64_t i = range.first; i < range.last; ++i)
    if (!have[i - range.first]) todo.push_back(i);
  if (!quiet && writer && writer->resumed())
    std::fprintf(stderr, "%sresuming: %zu members already done, %zu to run (%zu failed ones re-run)\n",
                 prefix.c_str(), done.size(), todo.size(), writer->dropped_failed());
  run_forms::Progress progress(todo.size(), prefix, quiet);
  std::mutex mutex;
  std::vector<MemberResult> fresh = ParallelMap(todo, threads, [&](std::uint64_t i) {
    if (writer && writer->failed()) return MemberResult{};  // the write failure ends the run
    MemberResult r = RunMember(e, i);
    if (writer) writer->Append(r);
    const std::lock_guard<std::mutex> lock(mutex);
    progress.Done();
    return r;
  });
  if (writer) writer->Close();  // every member on disk (an OutputIoError when not)
  done.insert(done.end(), fresh.begin(), fresh.end());
  std::sort(done.begin(), done.end(),
            [](const MemberResult& a, const MemberResult& b) { return a.member < b.member; });
  return done;
}

}  // namespace smc::ensemble
