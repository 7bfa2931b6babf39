#include "pipeline/ensemble/shards.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "pipeline/common/data_file.h"
#include "pipeline/common/input_error.h"
#include "pipeline/ensemble/member_json.h"
#include "pipeline/ensemble/member_stream.h"
#include "pipeline/report/atomic_fs.h"
#include "pipeline/report/owned_temporary.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/simulate/integrator.h"

namespace smc::ensemble {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using report::OutputIoError;

constexpr int kVersion = 2;

json HeaderJson(const MembersFileHeader& h) {
  return {{"ensemble_members_file", kVersion}, {"scenario", h.scenario}, {"fingerprint", h.fingerprint},
          {"seed", h.seed}, {"members", h.members}, {"shard", h.shard}, {"shards", h.shards},
          {"cases", h.cases}, {"designs", h.designs}};
}

[[noreturn]] void Bad(const std::string& path, const std::string& key, std::uint64_t line,
                      const std::string& expected) {
  throw InputError(path, key, static_cast<int>(std::min<std::uint64_t>(line, 1u << 30)), expected);
}

std::uint64_t Whole(const json& j, const char* key, const std::string& path, std::uint64_t min) {
  if (!j.contains(key)) Bad(path, key, 1, "the header's '" + std::string(key) + "' (missing)");
  const json& v = j.at(key);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() < min)
    Bad(path, key, 1, "a whole number >= " + std::to_string(min) + " in [0, 2^64), got " + v.dump());
  return v.get<std::uint64_t>();
}

MembersFileHeader HeaderFromJson(std::string_view line, const std::string& path) {
  if (JsonTooDeepAt(line, 1) != std::string_view::npos) Bad(path, "header", 1, "the header line of a members file of `smc_repro ensemble`");
  const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("ensemble_members_file"))
    Bad(path, "header", 1, "the header line of a members file of `smc_repro ensemble` (none here)");
  const json& version = j.at("ensemble_members_file");
  if (version == 1)
    Bad(path, "ensemble_members_file", 1,
        "a members file of version 2 (this one was written by an older smc_repro, whose member "
        "lines carry no check; run the shard again into a new file)");
  if (version != kVersion) Bad(path, "ensemble_members_file", 1, "version 2, got " + version.dump());
  static const std::set<std::string> keys = {"ensemble_members_file", "scenario", "fingerprint", "seed",
                                             "members", "shard", "shards", "cases", "designs"};
  for (const auto& [k, v] : j.items())
    if (!keys.count(k)) Bad(path, k, 1, "only the keys of a members file's header (unknown key '" + k + "')");
  MembersFileHeader h;
  for (const char* k : {"scenario", "fingerprint"})
    if (!j.contains(k) || !j.at(k).is_string()) Bad(path, k, 1, "a text");
  h.scenario = j.at("scenario").get<std::string>();
  h.fingerprint = j.at("fingerprint").get<std::string>();
  h.seed = Whole(j, "seed", path, 0);
  h.members = Whole(j, "members", path, 1);
  h.shards = Whole(j, "shards", path, 1);
  h.shard = Whole(j, "shard", path, 0);
  if (h.shard >= h.shards)
    Bad(path, "shard", 1, "a shard below shards (" + std::to_string(h.shards) + "), got " + std::to_string(h.shard));
  h.cases = Whole(j, "cases", path, 1);
  h.designs = Whole(j, "designs", path, 1);
  return h;
}

// The check of a member line: the fingerprint of the run and the line's own text.
std::string LineCheck(const std::string& fingerprint, const std::string& member_text) {
  return Fingerprint(fingerprint + "\n" + member_text);
}

std::string MemberRange(const ShardRange& r) {
  return "[" + std::to_string(r.first) + ", " + std::to_string(r.last) + ")";
}

// One member line, validated against the file's header.
MemberResult MemberFromLine(std::string_view line, const MembersFileHeader& h, const std::string& path,
                            std::uint64_t n) {
  if (JsonTooDeepAt(line, 8) != std::string_view::npos) Bad(path, "member", n, "a member record (nested deeper than one is)");
  json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) Bad(path, "member", n, "one JSON object per line, a member record");
  if (!j.contains("check") || !j.at("check").is_string())
    Bad(path, "check", n, "the line's check (every member line of a members file carries one)");
  const std::string check = j.at("check").get<std::string>();
  j.erase("check");
  if (check != LineCheck(h.fingerprint, j.dump()))
    Bad(path, "check", n,
        "a member line written for this file's run (fingerprint " + h.fingerprint +
            "): this line was copied from another run or changed");
  MemberResult m;
  try {
    m = MemberFromJson(j);
  } catch (const std::invalid_argument& e) {
    Bad(path, "member", n, std::string("a member record (") + e.what() + ")");
  }
  const ShardRange range = ShardMembers(h.members, h.shard, h.shards);
  if (m.member < range.first || m.member >= range.last)
    Bad(path, "member", n, "a member of shard " + std::to_string(h.shard) + "/" + std::to_string(h.shards) +
                                ", in " + MemberRange(range) + ", got " + std::to_string(m.member));
  if (m.records.size() != h.cases || m.factors.size() != h.cases)
    Bad(path, "cases", n, std::to_string(h.cases) + " cases (the scenario's), got " + std::to_string(m.records.size()));
  for (const auto& row : m.records)
    if (row.size() != h.designs)
      Bad(path, "designs", n,
          std::to_string(h.designs) + " designs in each case (the scenario's), got " + std::to_string(row.size()));
  return m;
}

[[noreturn]] void IoFail(const std::string& what, const std::string& path, int err) {
  throw OutputIoError("cannot " + what + " " + path + ": " + std::strerror(err));
}

}  // namespace

ShardRange ShardMembers(std::uint64_t members, std::uint64_t shard, std::uint64_t shards) {
  // 128-bit products keep floor(i N / n) exact for any N, n below 2^64.
  const auto bound = [&](std::uint64_t i) {
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(i) * members) / shards);
  };
  return {bound(shard), bound(shard + 1)};
}

void ParseShard(const std::string& text, std::uint64_t* shard, std::uint64_t* shards) {
  const auto bad = [&] {
    return std::invalid_argument("--shard '" + text +
                                 "': expected i/n with 0 <= i < n < 2^64 (whole numbers), e.g. 0/3");
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) throw bad();
  std::uint64_t parts[2];
  const std::string pieces[2] = {text.substr(0, slash), text.substr(slash + 1)};
  for (int k = 0; k < 2; ++k) {
    if (pieces[k].find_first_not_of("0123456789") != std::string::npos) throw bad();
    errno = 0;
    parts[k] = std::strtoull(pieces[k].c_str(), nullptr, 10);
    if (errno == ERANGE) throw bad();
  }
  if (parts[1] == 0 || parts[0] >= parts[1]) throw bad();
  *shard = parts[0];
  *shards = parts[1];
}

std::string Fingerprint(const std::string& text) {
  std::uint64_t h = 0;
  for (unsigned char c : text) h = SplitMix64(h ^ c);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

MembersFile ParseMembersFile(const std::string& path, const std::string& text) {
  MembersFile f;
  if (text.empty()) Bad(path, "header", 1, "a members file of `smc_repro ensemble` (the file is empty)");
  std::map<std::uint64_t, std::uint64_t> line_of;  // member -> line
  std::size_t pos = 0;
  for (std::uint64_t n = 1; pos < text.size(); ++n) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) {  // cut by a kill during its write: that member runs again
      if (n == 1) Bad(path, "header", 1, "a header line that ends in a newline (the file is torn)");
      f.torn_last_line = true;
      break;
    }
    const std::string_view line(text.data() + pos, end - pos);
    if (n == 1) {
      f.header = HeaderFromJson(line, path);
    } else {
      MemberResult m = MemberFromLine(line, f.header, path, n);
      const auto [it, fresh] = line_of.emplace(m.member, n);
      if (!fresh)
        Bad(path, "member", n, "each member once (member " + std::to_string(m.member) + " is also on line " +
                                   std::to_string(it->second) + ")");
      f.members.push_back(std::move(m));
      f.lines.push_back(n);
    }
    pos = end + 1;
    f.good_bytes = pos;
  }
  return f;
}

MembersFile ReadMembersFile(const std::string& path) {
  return ParseMembersFile(path, ReadDataFile(path, kMaxMembersFileBytes, "members file"));
}

std::string OtherRun(const MembersFileHeader& a, const MembersFileHeader& b, bool same_shard) {
  std::string why;
  const auto differ = [&](const char* what, const std::string& x, const std::string& y) {
    if (x != y && why.empty()) why = std::string(what) + " " + x + " (this run's: " + y + ")";
  };
  differ("scenario", "'" + a.scenario + "'", "'" + b.scenario + "'");
  differ("fingerprint", a.fingerprint, b.fingerprint);
  differ("seed", std::to_string(a.seed), std::to_string(b.seed));
  differ("members", std::to_string(a.members), std::to_string(b.members));
  differ("cases", std::to_string(a.cases), std::to_string(b.cases));
  differ("designs", std::to_string(a.designs), std::to_string(b.designs));
  if (same_shard)
    differ("shard", std::to_string(a.shard) + "/" + std::to_string(a.shards),
           std::to_string(b.shard) + "/" + std::to_string(b.shards));
  return why;
}

bool MemberFailed(const MemberResult& m) {
  const std::string collapse = sim::ToString(sim::RunStatus::kStepSizeCollapse);
  const std::string max_steps = sim::ToString(sim::RunStatus::kMaxStepsExceeded);
  for (const auto& row : m.records)
    for (const Record& r : row)
      if (r.metrics.status == MemberStatus::kRunFailed &&
          (r.metrics.message == collapse || r.metrics.message == max_steps))
        return true;
  return false;
}

std::string MembersFileText(const MembersFileHeader& header, const std::vector<MemberResult>& members) {
  std::string text = HeaderJson(header).dump() + "\n";
  for (const MemberResult& m : members) text += MemberLine(header, m) + "\n";
  return text;
}

std::string MemberLine(const MembersFileHeader& header, const MemberResult& m) {
  json j = ToJson(m);
  const std::string check = LineCheck(header.fingerprint, j.dump());
  j["check"] = check;
  return j.dump();
}

MembersWriter::MembersWriter(const std::string& path, const MembersFileHeader& header,
                             bool rerun_failed, std::vector<MemberResult>* done)
    : path_(path), header_(header) {
  try {
    Open(rerun_failed, done);
  } catch (...) {
    // A refused or failed file leaves no descriptor open (the fuzzer ran out of them).
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    throw;
  }
}

void MembersWriter::Open(bool rerun_failed, std::vector<MemberResult>* done) {
  const std::string& path = path_;
  const MembersFileHeader& header = header_;
  done->clear();
  struct stat lst {}, st {};
  const bool present = lstat(path.c_str(), &lst) == 0;
  if (!present && errno != ENOENT && errno != ENOTDIR) IoFail("inspect", path, errno);
  if (present && S_ISLNK(lst.st_mode) && stat(path.c_str(), &st) != 0)
    throw report::OutputRefused(path + " is a symbolic link to nothing (" + std::strerror(errno) +
                                "); give the members file itself or a link to it");
  if (!present) {
    Create(path, header);
    return;
  }
  resumed_ = true;
  const auto not_regular = [&] {
    return InputError(path, "members file", 0, "a regular members file (FIFOs, devices and folders are refused)");
  };
  if (stat(path.c_str(), &st) != 0) IoFail("inspect", path, errno);
  if (!S_ISREG(st.st_mode)) throw not_regular();
  fd_ = open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd_ < 0) IoFail("open", path, errno);
  if (fstat(fd_, &st) != 0) IoFail("inspect", path, errno);
  if (!S_ISREG(st.st_mode)) throw not_regular();
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK)
      throw InputError(path, "members file", 0, "a members file no other smc_repro is writing (one is)");
    IoFail("lock", path, errno);
  }
  const MembersFile f = ReadMembersFile(path);
  if (const std::string why = OtherRun(f.header, header, true); !why.empty())
    Bad(path, "header", 1,
        "members of this run: it holds members of another run (" + why +
            "); remove it or choose another file");
  std::string kept = HeaderJson(f.header).dump() + "\n";
  for (const MemberResult& m : f.members) {
    if (rerun_failed && MemberFailed(m)) {
      ++rerun_;
      continue;
    }
    kept += MemberLine(header, m) + "\n";
    done->push_back(m);
  }
  if (rerun_ > 0) {  // failed members dropped: the file is rewritten whole
    Rewrite(path, kept, st.st_mode & 07777);
    return;
  }
  if (f.torn_last_line) {  // cut the torn line off, in place
    if (ftruncate(fd_, static_cast<off_t>(f.good_bytes)) != 0 || fsync(fd_) != 0) IoFail("write", path, errno);
  }
  size_ = f.good_bytes;
}

void MembersWriter::Create(const std::string& path, const MembersFileHeader& header) {
  if (const auto dir = fs::path(path).parent_path(); !dir.empty()) report::fs_ops::CreateFolders(dir);
  fd_ = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) IoFail("create", path, errno);
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) IoFail("lock", path, errno);
  const std::string text = HeaderJson(header).dump() + "\n";
  if (!report::fs_ops::WriteAll(fd_, text) || fsync(fd_) != 0) {
    const int err = errno;
    unlink(path.c_str());  // made just now (O_EXCL): this run's own
    IoFail("write", path, err);
  }
  size_ = text.size();
}

void MembersWriter::Rewrite(const std::string& path, const std::string& kept, unsigned mode) {
  std::error_code ec;
  const fs::path real = fs::canonical(path, ec);
  if (ec) IoFail("resolve", path, ec.value());
  report::fs_ops::FolderLock lock(real.parent_path());
  report::fs_ops::RemoveStaleTemporaries(real);
  report::fs_ops::OwnedTemporary tmp(real, {"file"}, {});
  report::fs_ops::WriteFileSynced(tmp.file(), kept);
  if (chmod(tmp.file().c_str(), mode) != 0) IoFail("write", tmp.file().string(), errno);
  const int fresh = open(tmp.file().c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fresh < 0) IoFail("open", tmp.file().string(), errno);
  if (flock(fresh, LOCK_EX | LOCK_NB) != 0 || rename(tmp.file().c_str(), real.c_str()) != 0) {
    const int err = errno;
    close(fresh);
    IoFail("replace", path, err);
  }
  close(fd_);
  fd_ = fresh;
  size_ = kept.size();
  report::fs_ops::SyncFolder(real.parent_path());
}

MembersWriter::~MembersWriter() {
  if (fd_ >= 0) close(fd_);
}

bool MembersWriter::failed() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return !failure_.empty();
}

void MembersWriter::Append(const MemberResult& m) {
  const std::string line = MemberLine(header_, m) + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!failure_.empty()) throw OutputIoError(failure_);
  if (!report::fs_ops::WriteAll(fd_, line)) {
    const int err = errno;
    // Keep the file a sequence of complete lines: cut off what part of this line was written.
    ftruncate(fd_, static_cast<off_t>(size_));
    failure_ = "cannot write " + path_ + ": " + std::strerror(err) +
               " (it keeps the members written before; run the same command again to resume)";
    throw OutputIoError(failure_);
  }
  size_ += line.size();
}

void MembersWriter::Close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (fsync(fd) != 0) {
    const int err = errno;
    close(fd);
    IoFail("write", path_, err);
  }
  if (close(fd) != 0) IoFail("write", path_, errno);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!failure_.empty()) throw OutputIoError(failure_);
}

std::vector<MemberResult> MergeMembers(const std::vector<std::string>& paths,
                                       const std::vector<MembersFile>& files,
                                       const MembersFileHeader& want) {
  if (files.empty()) throw InputError("command line", "shards", 0, "at least one members file");
  std::map<std::uint64_t, std::pair<const MemberResult*, std::size_t>> by_index;  // -> (member, file)
  for (std::size_t k = 0; k < files.size(); ++k) {
    const MembersFile& f = files[k];
    if (const std::string why = OtherRun(f.header, want, false); !why.empty())
      Bad(paths[k], "header", 1,
          "a shard of this scenario as it is now: it belongs to another run (" + why +
              "; the scenario, or the --wave-loads / --sea-redraw given, changed since?)");
    for (std::size_t i = 0; i < f.members.size(); ++i) {
      const MemberResult& m = f.members[i];
      auto [it, inserted] = by_index.emplace(m.member, std::pair{&m, k});
      if (!inserted && ToJson(*it->second.first).dump() != ToJson(m).dump())
        Bad(paths[k], "member", f.lines[i],
            "member " + std::to_string(m.member) + " with the numbers it has in " + paths[it->second.second] +
                " (it appears twice with different numbers)");
    }
  }
  std::vector<MemberResult> out;
  out.reserve(by_index.size());
  for (std::uint64_t i = 0; i < want.members; ++i) {
    auto it = by_index.find(i);
    if (it == by_index.end())
      throw InputError(paths.front(), "shards", 0,
                       "shard files that hold every member: member " + std::to_string(i) + " of " +
                           std::to_string(want.members) + " is in none of the files");
    out.push_back(*it->second.first);
  }
  return out;
}

}  // namespace smc::ensemble
