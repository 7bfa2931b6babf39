#include "pipeline/report/report_dir.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pipeline/report/atomic_fs.h"

namespace smc::report {
namespace fs = std::filesystem;
namespace {

constexpr const char* kMarkerText =
    "smc_repro report folder: the next run writing here replaces it as a whole.\n";
constexpr std::uintmax_t kLargestResultJson = 64u << 20;

// The absolute, normalised target; "." / ".." / "/" are not report folders.
fs::path Target(const std::string& given) {
  fs::path p = fs::absolute(fs::path(given)).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  const std::string leaf = p.filename().string();
  if (given.empty() || leaf.empty() || leaf == "." || leaf == ".." || p == p.root_path())
    throw OutputRefused("output path '" + given + "': a folder path that names a folder");
  return p;
}

bool OnlyPlainFiles(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (!e.is_regular_file(ec) || e.is_symlink(ec)) return false;
  return !ec;
}

// A folder written before the marker existed: result.json with this tool's provenance.
bool IsLegacyReport(const fs::path& dir) {
  const fs::path json = dir / "result.json";
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(json, ec)) || !OnlyPlainFiles(dir)) return false;
  const auto size = fs::file_size(json, ec);
  if (ec || size > kLargestResultJson) return false;
  std::ifstream in(json, std::ios::binary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("provenance") || !j.contains("scenario")) return false;
  const auto& p = j["provenance"];
  return p.is_object() && p.contains("git_revision") && p.contains("libraries");
}

// "" when `target` may receive a report, else why not.
std::string Refusal(const fs::path& target, const std::string& given) {
  std::error_code ec;
  const auto st = fs::symlink_status(target, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw OutputIoError("cannot inspect " + given + ": " + ec.message());
  if (!fs::exists(st)) return "";
  if (fs::is_symlink(st)) return given + " is a symbolic link (give the folder itself)";
  if (!fs::is_directory(st))
    return given + " exists and is not a folder (a report is a folder)";
  if (fs::is_empty(target, ec) || IsReportFolder(target.string())) return "";
  return given + " is a folder that is not a report of smc_repro (it has no " +
         std::string(kReportMarker) + " marker); choose another output folder";
}

}  // namespace

void ReportDir::Add(std::string name, std::string content) {
  files_.emplace_back(std::move(name), std::move(content));
}

bool IsReportFolder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return false;
  if (fs::is_regular_file(fs::symlink_status(fs::path(dir) / kReportMarker, ec))) return true;
  return IsLegacyReport(dir);
}

void CheckReportTarget(const std::string& dir) {
  const std::string why = Refusal(Target(dir), dir);
  if (!why.empty()) throw OutputRefused("refusing to write the report: " + why + "; nothing was written");
}

void CheckFileTarget(const std::string& path, const std::string& own_prefix) {
  const fs::path target = Target(path);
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
  const fs::path target = Target(out_dir);
  const fs::path parent = target.parent_path();
  fs_ops::CreateFolders(parent);
  fs_ops::FolderLock lock(parent);
  CheckReportTarget(out_dir);  // again, under the lock
  fs_ops::RemoveStaleTemporaries(target);
  const fs::path tmp = fs_ops::TemporaryFor(target);
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (!fs::create_directory(tmp, ec) || ec)
    throw OutputIoError("cannot create folder " + tmp.string() + ": " + ec.message());
  try {
    for (const auto& [name, content] : files_) {
      fs_ops::WriteFileSynced(tmp / name, content);
      fs_ops::StopPoint("temp_partial");
    }
    fs_ops::StopPoint("temp_written");
    fs_ops::WriteFileSynced(tmp / kReportMarker, kMarkerText);
    fs_ops::SyncFolder(tmp);
    fs_ops::StopPoint("temp_marked");
    if (fs::exists(fs::symlink_status(target, ec))) {
      fs_ops::Exchange(tmp, target);  // tmp now holds the old report
      fs_ops::SyncFolder(parent);
      fs_ops::StopPoint("exchanged");
    } else {
      fs_ops::RenameNoReplace(tmp, target);
      fs_ops::SyncFolder(parent);
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  fs::remove_all(tmp, ec);
  fs_ops::StopPoint("removed");
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const fs::path target = Target(path);
  const fs::path parent = target.parent_path();
  fs_ops::CreateFolders(parent);
  fs_ops::FolderLock lock(parent);
  fs_ops::RemoveStaleTemporaries(target);
  const fs::path tmp = fs_ops::TemporaryFor(target);
  std::error_code ec;
  fs::remove(tmp, ec);
  try {
    fs_ops::WriteFileSynced(tmp, content);
    fs_ops::StopPoint("file_written");
    fs::rename(tmp, target, ec);
    if (ec) throw OutputIoError("cannot replace " + path + ": " + ec.message());
    fs_ops::SyncFolder(parent);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace smc::report
