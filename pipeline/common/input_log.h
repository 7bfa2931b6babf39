#pragma once
// Which input files a computation read, each with the SHA-256 of the bytes it read: the
// dependencies by which the result store (pipeline/store/) knows that a stored report is still
// the report its inputs give. Recorded where files are read (ReadInputFile, the committed
// studies a report cites, the rounding intervals' re-read of the model), not declared by hand,
// so a new input cannot be forgotten.
//
// A log is attached to the calling thread with ScopedInputLog; ParallelMap (parallel_map.h)
// attaches the caller's log to its worker threads, so reads anywhere in a job are recorded. A
// read on a thread with no log while a log is attached anywhere in the process is counted
// (UntrackedInputReads): the store then keeps nothing of that run rather than trust it.
#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

namespace smc {

class InputLog {
 public:
  // path -> SHA-256 hex of its bytes. A path read twice with different bytes keeps the text
  // "changed-during-run", which matches no file: the result is then never reused.
  void Add(const std::string& path, const std::string& sha256);
  std::map<std::string, std::string> reads() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::string> reads_;
};

// The calling thread's log while in scope (nullptr detaches); restores the previous one.
class ScopedInputLog {
 public:
  explicit ScopedInputLog(InputLog* log);
  ~ScopedInputLog();
  ScopedInputLog(const ScopedInputLog&) = delete;
  ScopedInputLog& operator=(const ScopedInputLog&) = delete;

 private:
  InputLog* previous_;
};

InputLog* CurrentInputLog();

// Records that `path` (made absolute and normal) was read with these bytes (into the calling
// thread's log, if any).
void NoteInputRead(const std::string& path, std::string_view bytes);

// Records that `path` was looked for and is not there (or is not a regular file): a dependency
// too, with the empty digest that the store gives a file it cannot read, so a result computed
// without the file is not reused once the file appears (a committed study added later).
void NoteInputAbsent(const std::string& path);

// Reads noted on a thread with no log while some ScopedInputLog was alive (process-wide).
std::size_t UntrackedInputReads();

}  // namespace smc
