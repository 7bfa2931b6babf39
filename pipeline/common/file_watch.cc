#include "pipeline/common/file_watch.h"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <thread>

namespace smc {
namespace {

namespace fs = std::filesystem;
constexpr std::uint32_t kEvents = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM;

std::string Normal(const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  return (ec ? fs::path(path) : abs).lexically_normal().string();
}

}  // namespace

FileWatch::FileWatch(bool force_polling, std::chrono::milliseconds poll_interval)
    : poll_interval_(poll_interval) {
  if (!force_polling) inotify_fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
}

FileWatch::~FileWatch() {
  if (inotify_fd_ >= 0) close(inotify_fd_);
}

bool FileWatch::WatchFolder(const std::string& folder) {
  const std::string dir = Normal(folder);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  if (polling()) {
    if (!snapshots_.count(dir)) snapshots_[dir] = Scan(dir);
    return true;
  }
  for (const auto& [wd, f] : folders_)
    if (f == dir) return true;
  const int wd = inotify_add_watch(inotify_fd_, dir.c_str(), kEvents);
  if (wd < 0) return false;
  folders_[wd] = dir;
  return true;
}

FileWatch::Snapshot FileWatch::Scan(const std::string& folder) {
  Snapshot s;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const auto t = fs::last_write_time(it->path(), ec).time_since_epoch();
    s[it->path().string()] = {std::chrono::duration_cast<std::chrono::nanoseconds>(t).count(),
                              static_cast<long long>(it->file_size(ec))};
  }
  return s;
}

std::set<std::string> FileWatch::ReadEvents(int timeout_ms) {
  std::set<std::string> changed;
  pollfd p{inotify_fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return changed;
  alignas(inotify_event) std::array<char, 16384> buf{};
  for (;;) {
    const ssize_t n = read(inotify_fd_, buf.data(), buf.size());
    if (n <= 0) break;
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buf.data() + at);
      const auto folder = folders_.find(e->wd);
      if (folder != folders_.end() && e->len > 0)
        changed.insert((fs::path(folder->second) / e->name).lexically_normal().string());
      at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
    }
  }
  return changed;
}

std::set<std::string> FileWatch::Poll() {
  std::set<std::string> changed;
  for (auto& [folder, before] : snapshots_) {
    Snapshot now = Scan(folder);
    for (const auto& [file, stamp] : now) {
      const auto it = before.find(file);
      if (it == before.end() || it->second != stamp) changed.insert(file);
    }
    for (const auto& [file, stamp] : before)
      if (!now.count(file)) changed.insert(file);
    before = std::move(now);
  }
  return changed;
}

std::set<std::string> FileWatch::Wait(std::chrono::milliseconds timeout, std::chrono::milliseconds settle) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  std::set<std::string> changed;
  const auto next = [&](std::chrono::milliseconds wait) {
    if (!polling()) return ReadEvents(static_cast<int>(wait.count()));
    std::this_thread::sleep_for(std::min(wait, poll_interval_));
    return Poll();
  };
  while (changed.empty()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return changed;
    changed = next(left);
  }
  for (std::set<std::string> more = next(settle); !more.empty(); more = next(settle))
    changed.insert(more.begin(), more.end());
  return changed;
}

}  // namespace smc
