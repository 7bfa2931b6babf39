#include "pipeline/report/report_dir.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "pipeline/report/atomic_fs.h"
#include "pipeline/report/owned_temporary.h"

namespace smc::report {
namespace fs = std::filesystem;
namespace {

constexpr std::uintmax_t kLargestResultJson = 64u << 20;
constexpr std::uintmax_t kLargestMarker = 1u << 20;
constexpr size_t kForeignNamed = 5;  // a refusal names at most this many entries

// The absolute, normalised target; "." / ".." / "/" are not report folders.
fs::path Target(const std::string& given) {
  fs::path p = fs::absolute(fs::path(given)).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  const std::string leaf = p.filename().string();
  if (given.empty() || leaf.empty() || leaf == "." || leaf == ".." || p == p.root_path())
    throw OutputRefused("output path '" + given + "': a folder path that names a folder");
  return p;
}

// The first component of `target`'s parents that exists and is not a folder, or "".
std::string FileOnThePath(const fs::path& target) {
  std::error_code ec;
  for (fs::path p = target.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path()) {
    const auto st = fs::status(p, ec);
    if (fs::is_directory(st)) return "";
    if (fs::exists(st)) return p.string();
  }
  return "";
}

std::string ReadSmall(const fs::path& file, std::uintmax_t largest) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size > largest) return "";
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A folder written before the marker existed: result.json with this tool's provenance.
bool HasOwnResultJson(const fs::path& dir) {
  const fs::path json = dir / "result.json";
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(json, ec))) return false;
  const nlohmann::json j =
      nlohmann::json::parse(ReadSmall(json, kLargestResultJson), nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("provenance") || !j.contains("scenario")) return false;
  const auto& p = j["provenance"];
  return p.is_object() && p.contains("git_revision") && p.contains("libraries");
}

// What `dir` (an existing folder) is to this tool.
enum class FolderKind { kListed, kLegacy, kForeignMarker, kNotReport };

FolderKind KindOf(const fs::path& dir, std::set<std::string>* listed) {
  std::error_code ec;
  const fs::path marker = dir / kReportMarker;
  const auto st = fs::symlink_status(marker, ec);
  if (fs::exists(st)) {
    if (!fs::is_regular_file(st)) return FolderKind::kForeignMarker;
    Marker m = ParseMarker(ReadSmall(marker, kLargestMarker));
    if (m.kind == Marker::Kind::kForeign) return FolderKind::kForeignMarker;
    if (m.kind == Marker::Kind::kLegacy) return FolderKind::kLegacy;
    *listed = std::move(m.files);
    return FolderKind::kListed;
  }
  return HasOwnResultJson(dir) ? FolderKind::kLegacy : FolderKind::kNotReport;
}

// The entries of `dir` that are not plain files named in `owned` (a folder with a trailing
// '/'), sorted; `owned` null: any plain file is owned.
std::vector<std::string> ForeignEntries(const fs::path& dir, const std::set<std::string>* owned) {
  std::vector<std::string> foreign;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto st = e.symlink_status(ec);
    if (fs::is_directory(st)) foreign.push_back(name + "/");
    else if (!fs::is_regular_file(st) || (owned && !owned->count(name))) foreign.push_back(name);
  }
  if (ec) throw OutputIoError("cannot list " + dir.string() + ": " + ec.message());
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

std::string NameList(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size() && i < kForeignNamed; ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  if (names.size() > kForeignNamed) s += " and " + std::to_string(names.size() - kForeignNamed) + " more";
  return s;
}

// The files that the report in `dir` owns (kListed: its list; kLegacy: `will_write`, its
// result.json; both: the marker); `will_write` null before the report is known.
std::set<std::string> Owned(FolderKind kind, std::set<std::string> listed,
                            const std::vector<std::string>* will_write) {
  if (kind == FolderKind::kLegacy && will_write) {
    listed.insert(will_write->begin(), will_write->end());
    listed.insert("result.json");
  }
  listed.insert(kReportMarker);
  return listed;
}

// "" when `target` may receive a report of the files `will_write` (null: not known yet),
// else why not. `owned` receives the files of the old report, which the commit removes.
std::string Refusal(const fs::path& target, const std::string& given,
                    const std::vector<std::string>* will_write, std::set<std::string>* owned) {
  if (const std::string file = FileOnThePath(target); !file.empty())
    return "output path " + given + ": " + file + " exists and is not a folder";
  std::error_code ec;
  const auto st = fs::symlink_status(target, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw OutputIoError("cannot inspect " + given + ": " + ec.message());
  if (!fs::exists(st)) return "";
  if (fs::is_symlink(st)) return given + " is a symbolic link (give the folder itself)";
  if (!fs::is_directory(st))
    return given + " exists and is not a folder (a report is a folder)";
  if (fs::is_empty(target, ec)) return "";
  std::set<std::string> listed;
  const FolderKind kind = KindOf(target, &listed);
  if (kind == FolderKind::kNotReport)
    return given + " is a folder that is not a report of smc_repro (it has no " +
           std::string(kReportMarker) + " marker); choose another output folder";
  if (kind == FolderKind::kForeignMarker)
    return given + " holds a " + std::string(kReportMarker) +
           " that smc_repro did not write; choose another output folder";
  const bool provisional = kind == FolderKind::kLegacy && !will_write;
  *owned = Owned(kind, std::move(listed), will_write);
  const std::vector<std::string> foreign = ForeignEntries(target, provisional ? nullptr : owned);
  if (foreign.empty()) return "";
  const bool one = foreign.size() == 1;
  return given + " holds " + NameList(foreign) + ", which smc_repro did not write (" +
         (kind == FolderKind::kListed ? "its " + std::string(kReportMarker) + " does not list " +
                                            (one ? "it" : "them")
                                      : std::string("not a file of this report")) +
         "); move " + (one ? "it" : "them") + " out of " + given +
         " (or choose another output folder) and run again";
}

[[noreturn]] void Refuse(const std::string& why) {
  throw OutputRefused("refusing to write the report: " + why + "; nothing was written");
}

std::vector<std::string> Names(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> names;
  for (const auto& [name, content] : files) {
    if (name.empty() || name.find_first_of("/\n") != std::string::npos || name == kReportMarker ||
        name == "." || name == ".." || std::find(names.begin(), names.end(), name) != names.end())
      throw std::logic_error("ReportDir: '" + name + "' is not a plain file name given once");
    names.push_back(name);
  }
  return names;
}

}  // namespace

void ReportDir::Add(std::string name, std::string content) {
  files_.emplace_back(std::move(name), std::move(content));
}

bool ReportDir::Replace(const std::string& name, std::string content) {
  for (auto& [file, text] : files_)
    if (file == name) {
      text = std::move(content);
      return true;
    }
  return false;
}

bool IsReportFolder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return false;
  std::set<std::string> listed;
  const FolderKind kind = KindOf(dir, &listed);
  return kind == FolderKind::kListed || kind == FolderKind::kLegacy;
}

void CheckReportTarget(const std::string& dir) {
  std::set<std::string> owned;
  const std::string why = Refusal(Target(dir), dir, nullptr, &owned);
  if (!why.empty()) Refuse(why);
}

void ReportDir::CheckTarget(const std::string& out_dir) const {
  const std::vector<std::string> names = Names(files_);
  std::set<std::string> owned;
  const std::string why = Refusal(Target(out_dir), out_dir, &names, &owned);
  if (!why.empty()) Refuse(why);
}

void CheckFileTarget(const std::string& path, const std::string& own_prefix) {
  const fs::path target = Target(path);
  if (const std::string file = FileOnThePath(target); !file.empty())
    throw OutputRefused("refusing to write " + path + ": " + file + " exists and is not a folder; nothing was written");
  std::error_code ec;
  const auto st = fs::symlink_status(target, ec);
  if (!fs::exists(st)) return;
  std::string head(own_prefix.size(), '\0');
  if (fs::is_regular_file(st)) {
    std::ifstream in(target, std::ios::binary);
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    if (in && head == own_prefix) return;
  }
  throw OutputRefused("refusing to replace " + path +
                      ": it exists and was not written by smc_repro; nothing was written");
}

void ReportDir::Commit(const std::string& out_dir) const {
  const std::vector<std::string> names = Names(files_);
  const fs::path target = Target(out_dir);
  const fs::path parent = target.parent_path();
  fs_ops::CreateFolders(parent);
  fs_ops::FolderLock lock(parent);
  std::set<std::string> owned;  // the old report's files
  const std::string why = Refusal(target, out_dir, &names, &owned);  // again, under the lock
  if (!why.empty()) Refuse(why);
  fs_ops::RemoveStaleTemporaries(target);
  // Its destructor removes what the temporary owns: this run's files before the exchange,
  // the old report's after it (owned_temporary.h).
  fs_ops::OwnedTemporary tmp(target, names, owned);
  const fs::path report = tmp.report();
  if (mkdir(report.c_str(), 0755) != 0)
    throw OutputIoError("cannot create folder " + report.string() + ": " + std::strerror(errno));
  std::vector<fs_ops::FileToWrite> writes;
  for (const auto& [name, content] : files_) writes.push_back({report / name, &content});
  fs_ops::WriteFilesSynced(writes, [] { fs_ops::StopPoint("temp_partial"); });
  fs_ops::StopPoint("temp_written");
  fs_ops::WriteFileSynced(report / kReportMarker, MarkerText(names));
  fs_ops::SyncFolder(report);
  fs_ops::StopPoint("temp_marked");
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target, ec))) {
    fs_ops::Exchange(report, target, tmp.aside());  // `report` (or `aside`) now holds the old report
    fs_ops::SyncFolder(parent);
    fs_ops::StopPoint("exchanged");
  } else {
    fs_ops::RenameNoReplace(report, target);
    fs_ops::SyncFolder(parent);
  }
  tmp.Dispose();
  fs_ops::StopPoint("removed");
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const fs::path target = Target(path);
  const fs::path parent = target.parent_path();
  fs_ops::CreateFolders(parent);
  fs_ops::FolderLock lock(parent);
  fs_ops::RemoveStaleTemporaries(target);
  fs_ops::OwnedTemporary tmp(target, {"file"}, {});
  fs_ops::WriteFileSynced(tmp.file(), content);
  fs_ops::StopPoint("file_written");
  std::error_code ec;
  fs::rename(tmp.file(), target, ec);
  if (ec) throw OutputIoError("cannot replace " + path + ": " + ec.message());
  fs_ops::SyncFolder(parent);
}

}  // namespace smc::report
