#include "pipeline/common/input_log.h"

#include <atomic>
#include <filesystem>

#include "pipeline/common/content_digest.h"

namespace smc {
namespace {

thread_local InputLog* current_log = nullptr;
std::atomic<int> attached_logs{0};
std::atomic<std::size_t> untracked_reads{0};

}  // namespace

void InputLog::Add(const std::string& path, const std::string& sha256) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto [it, inserted] = reads_.emplace(path, sha256);
  if (!inserted && it->second != sha256) it->second = "changed-during-run";
}

std::map<std::string, std::string> InputLog::reads() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reads_;
}

ScopedInputLog::ScopedInputLog(InputLog* log) : previous_(current_log) {
  current_log = log;
  if (log) ++attached_logs;
}

ScopedInputLog::~ScopedInputLog() {
  if (current_log) --attached_logs;
  current_log = previous_;
}

InputLog* CurrentInputLog() { return current_log; }

namespace {
void Note(const std::string& path, const std::string& digest) {
  if (current_log) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    current_log->Add(ec ? path : absolute.lexically_normal().string(), digest);
  } else if (attached_logs.load() > 0) {
    ++untracked_reads;
  }
}
}  // namespace

void NoteInputRead(const std::string& path, std::string_view bytes) { Note(path, Sha256Hex(bytes)); }

void NoteInputAbsent(const std::string& path) { Note(path, ""); }

std::size_t UntrackedInputReads() { return untracked_reads.load(); }

}  // namespace smc
