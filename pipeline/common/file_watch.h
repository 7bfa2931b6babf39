#pragma once
// Waiting for files to change, for `smc_repro watch`: inotify (Linux) on the folders that hold
// the watched files, or, where inotify is not available (or `force_polling`), a poll of the
// folders' entries (modification time and size) every `poll_interval`. Editors save by writing
// the file or by renaming a new one onto it; both are seen (IN_CLOSE_WRITE, IN_MOVED_TO,
// IN_CREATE, IN_DELETE; a changed time stamp or size when polling).
#include <chrono>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace smc {

class FileWatch {
 public:
  explicit FileWatch(bool force_polling = false,
                     std::chrono::milliseconds poll_interval = std::chrono::milliseconds(100));
  ~FileWatch();
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  // Watches the files of `folder` (not its sub-folders); a folder watched already is ignored.
  // false when the folder cannot be watched (it does not exist).
  bool WatchFolder(const std::string& folder);

  // Blocks until a watched file changes or `timeout` passes; the changed files (absolute,
  // normal paths), each once, after a quiet `settle` during which more changes are collected
  // (a save is often several events). Empty on a timeout.
  std::set<std::string> Wait(std::chrono::milliseconds timeout,
                             std::chrono::milliseconds settle = std::chrono::milliseconds(30));

  bool polling() const { return inotify_fd_ < 0; }

 private:
  using Snapshot = std::map<std::string, std::pair<long long, long long>>;  // file -> (mtime ns, size)
  std::set<std::string> ReadEvents(int timeout_ms);
  std::set<std::string> Poll();
  static Snapshot Scan(const std::string& folder);

  int inotify_fd_ = -1;
  std::chrono::milliseconds poll_interval_;
  std::map<int, std::string> folders_;  // inotify watch descriptor -> folder
  std::map<std::string, Snapshot> snapshots_;  // when polling: folder -> its files
};

}  // namespace smc
