#include "pipeline/report/owned_temporary.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "pipeline/report/atomic_fs.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/report/report_marker.h"

namespace smc::report::fs_ops {
namespace {

constexpr const char* kProofHeading =
    "smc_repro temporary folder: made by the process below for the target below; the next "
    "smc_repro run writing that target removes only the files listed here.\n";
constexpr std::uintmax_t kLargestProof = 1u << 20;

// The tokens of this process's temporaries that are still in use.
std::mutex live_mutex;
std::set<std::string>& LiveTokens() {
  static std::set<std::string> live;
  return live;
}
bool IsLive(const std::string& token) {
  const std::lock_guard<std::mutex> lock(live_mutex);
  return LiveTokens().count(token) > 0;
}

// "DEV:INO" of a folder (not following a symlink), "" when it is not one.
std::string FolderIdentity(const fs::path& p) {
  struct stat st {};
  if (lstat(p.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return "";
  return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
}

bool IsRegularFile(const fs::path& p) {
  struct stat st {};
  return lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
bool IsFolder(const fs::path& p) {
  struct stat st {};
  return lstat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}
bool Exists(const fs::path& p) {
  struct stat st {};
  return lstat(p.c_str(), &st) == 0;
}

struct Proof {
  std::string token, target, old_folder;
  long pid = 0;
  std::set<std::string> new_files, old_files;
};

std::string ProofText(const Proof& p) {
  std::string s = kProofHeading;
  s += "token " + p.token + "\npid " + std::to_string(p.pid) + "\ntarget " + p.target +
       "\nold-folder " + (p.old_folder.empty() ? "none" : p.old_folder) + "\n";
  for (const auto& n : p.new_files) s += "new " + n + "\n";
  for (const auto& n : p.old_files) s += "old " + n + "\n";
  return s;
}

// The (pid, token) of a name `.NAME.smc-tmp-PID-TOKEN`, or false.
bool ParseName(const std::string& name, const std::string& target, long* pid, std::string* token) {
  const std::string prefix = "." + target + ".smc-tmp-";
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  const std::string rest = name.substr(prefix.size());
  const auto dash = rest.find('-');
  if (dash == std::string::npos || dash == 0 || dash > 9) return false;
  const std::string digits = rest.substr(0, dash), hex = rest.substr(dash + 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos) return false;
  if (hex.size() != 32 || hex.find_first_not_of("0123456789abcdef") != std::string::npos) return false;
  *pid = std::stol(digits);
  *token = hex;
  return *pid > 0;
}

// The proof in `folder` when it is complete and agrees with the folder's name; else false.
bool ReadProof(const fs::path& folder, const std::string& target, long pid, const std::string& token,
               Proof* out) {
  const fs::path file = folder / kTemporaryProof;
  if (!IsFolder(folder) || !IsRegularFile(file)) return false;
  std::error_code ec;
  if (fs::file_size(file, ec) > kLargestProof || ec) return false;
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  if (text.compare(0, std::strlen(kProofHeading), kProofHeading) != 0 || text.back() != '\n') return false;
  std::istringstream lines(text.substr(std::strlen(kProofHeading)));
  Proof p;
  bool have_token = false, have_pid = false, have_target = false, have_old = false;
  for (std::string line; std::getline(lines, line);) {
    const auto space = line.find(' ');
    if (space == std::string::npos) return false;
    const std::string key = line.substr(0, space), value = line.substr(space + 1);
    if (key == "token") p.token = value, have_token = true;
    else if (key == "pid") {
      if (value.empty() || value.size() > 9 || value.find_first_not_of("0123456789") != std::string::npos)
        return false;
      p.pid = std::stol(value), have_pid = true;
    } else if (key == "target") p.target = value, have_target = true;
    else if (key == "old-folder") p.old_folder = value == "none" ? "" : value, have_old = true;
    else if (key == "new" && !value.empty()) p.new_files.insert(value);
    else if (key == "old" && !value.empty()) p.old_files.insert(value);
    else return false;
  }
  if (!(have_token && have_pid && have_target && have_old) || p.token != token || p.pid != pid ||
      p.target != target)
    return false;
  *out = std::move(p);
  return true;
}

// `NAME.smc-kept-PID` (or with the token when that exists) for what is left of a temporary.
void Keep(const fs::path& what, const fs::path& target, long pid, const std::string& token,
          const std::string& why) {
  const std::string base = target.filename().string() + ".smc-kept-" + std::to_string(pid);
  fs::path kept = target.parent_path() / base;
  if (Exists(kept)) kept = target.parent_path() / (base + "-" + token);
  std::error_code ec;
  if (!Exists(kept)) fs::rename(what, kept, ec);
  else ec = std::make_error_code(std::errc::file_exists);
  std::cerr << "smc_repro: " << why << "; they are kept in " << (ec ? what : kept).string() << "\n";
}

// Removes from the report folder `dir` the plain files in `owned` (and the report marker),
// then the folder; what remains is kept beside the target.
void DisposeReportFolder(const fs::path& dir, const std::set<std::string>& owned, const fs::path& target,
                         long pid, const std::string& token) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if ((owned.count(name) || name == kReportMarker) && IsRegularFile(e.path())) fs::remove(e.path(), ec);
  }
  if (rmdir(dir.c_str()) == 0 || !Exists(dir)) return;
  Keep(dir, target, pid, token,
       target.string() + " received files smc_repro did not write while it was replaced");
}

// Removes what the proved temporary `folder` owns; restores an old report moved aside
// when the target is absent. Anything else is kept beside the target.
void DisposeProved(const fs::path& folder, const fs::path& target, const Proof& p) {
  const fs::path aside = folder / "old", report = folder / "report", file = folder / "file";
  if (IsFolder(aside)) {
    if (!Exists(target)) {
      std::error_code ec;
      fs::rename(aside, target, ec);
      if (!ec) std::cerr << "smc_repro: restored the previous " << target.string()
                         << ", which a killed run had moved aside\n";
    } else {
      DisposeReportFolder(aside, p.old_files, target, p.pid, p.token);
    }
  }
  if (IsFolder(report)) {
    const bool is_old = !p.old_folder.empty() && FolderIdentity(report) == p.old_folder;
    DisposeReportFolder(report, is_old ? p.old_files : p.new_files, target, p.pid, p.token);
  }
  if (IsRegularFile(file)) unlink(file.c_str());
  std::error_code ec;
  bool only_proof = true;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().filename() != kTemporaryProof) only_proof = false;
  if (ec) return;
  if (only_proof) {
    unlink((folder / kTemporaryProof).c_str());
    rmdir(folder.c_str());
    return;
  }
  Keep(folder, target, p.pid, p.token,
       folder.string() + " holds files smc_repro did not write");
}

bool ProcessGone(long pid) { return kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

// True when `name` looks like a temporary of `target` by its name alone (this tool's names,
// current and older ones).
bool LooksLikeTemporary(const std::string& name, const std::string& target) {
  const auto starts = [&](const std::string& prefix) { return name.compare(0, prefix.size(), prefix) == 0; };
  return starts("." + target + ".smc-tmp-") || starts("." + target + ".smc-old-") ||
         starts(target + ".tmp-") || starts(target + ".old.tmp-");
}

}  // namespace

std::string RandomToken() {
  unsigned char bytes[16];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw OutputIoError(std::string("cannot draw a random token: ") + std::strerror(errno));
    got += static_cast<std::size_t>(n);
  }
  static const char* hex = "0123456789abcdef";
  std::string t;
  for (unsigned char b : bytes) t += {hex[b >> 4], hex[b & 15]};
  return t;
}

OwnedTemporary::OwnedTemporary(const fs::path& target, const std::vector<std::string>& new_files,
                               const std::set<std::string>& old_files)
    : target_(target) {
  Proof p;
  p.pid = getpid();
  p.target = target.filename().string();
  p.old_folder = FolderIdentity(target);
  p.new_files.insert(new_files.begin(), new_files.end());
  p.old_files = old_files;
  for (int attempt = 0;; ++attempt) {
    p.token = RandomToken();
    folder_ = target.parent_path() /
              ("." + p.target + ".smc-tmp-" + std::to_string(p.pid) + "-" + p.token);
    if (mkdir(folder_.c_str(), 0755) == 0) break;
    if (errno != EEXIST || attempt == 8)
      throw OutputIoError("cannot create folder " + folder_.string() + ": " + std::strerror(errno));
  }
  token_ = p.token;
  {
    const std::lock_guard<std::mutex> lock(live_mutex);
    LiveTokens().insert(token_);
  }
  try {
    // Not fsync'ed: after a crash of the system a temporary without its proof is only left
    // alone (and named on stderr), never removed.
    const std::string text = ProofText(p);
    const fs::path proof = folder_ / kTemporaryProof;
    const int fd = fs_ops::CreateAndWrite(proof, text);
    if (close(fd) != 0) throw OutputIoError("cannot write " + proof.string() + ": " + std::strerror(errno));
  } catch (...) {
    Dispose();
    throw;
  }
}

OwnedTemporary::~OwnedTemporary() { Dispose(); }

void OwnedTemporary::Dispose() {
  if (disposed_) return;
  disposed_ = true;
  Proof p;
  long pid = 0;
  std::string token;
  if (ParseName(folder_.filename().string(), target_.filename().string(), &pid, &token) &&
      ReadProof(folder_, target_.filename().string(), pid, token, &p)) {
    DisposeProved(folder_, target_, p);
  } else if (IsFolder(folder_)) {
    rmdir(folder_.c_str());  // an empty folder whose proof could not be written
  }
  const std::lock_guard<std::mutex> lock(live_mutex);
  LiveTokens().erase(token_);
}

void RemoveStaleTemporaries(const fs::path& target) {
  const std::string name = target.filename().string();
  std::error_code ec;
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(target.parent_path(), ec)) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  for (const fs::path& path : entries) {
    const std::string n = path.filename().string();
    if (!LooksLikeTemporary(n, name)) continue;
    long pid = 0;
    std::string token;
    Proof p;
    if (ParseName(n, name, &pid, &token) && ReadProof(path, name, pid, token, &p)) {
      const bool mine = pid == getpid();
      if ((mine && !IsLive(token)) || (!mine && ProcessGone(pid))) DisposeProved(path, target, p);
      continue;  // else its process still writes it
    }
    if (IsReportFolder(path.string())) continue;  // a report that is named so, not a temporary
    std::cerr << "smc_repro: left alone " << path.string()
              << ": its name looks like a temporary of smc_repro, but it holds no proof ("
              << kTemporaryProof << " with its token) that smc_repro made it\n";
  }
}

}  // namespace smc::report::fs_ops
