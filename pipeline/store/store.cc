#include "pipeline/store/store.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "pipeline/common/content_digest.h"
#include "pipeline/report/atomic_fs.h"
#include "pipeline/report/owned_temporary.h"
#include "pipeline/report/report_dir.h"

namespace smc::store {
namespace {

namespace fs = std::filesystem;
constexpr std::string_view kMarkerName = ".smc-store";
constexpr std::string_view kMarkerHeading = "smc_repro result store 1\n";
constexpr std::string_view kMagic = "smc-store-entry 1\n";

std::string ReadPrefix(const fs::path& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string text(n, '\0');
  in.read(text.data(), static_cast<std::streamsize>(n));
  text.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return text;
}

bool IsOwnMarker(const fs::path& marker) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(marker, ec))) return false;
  const std::string text = ReadPrefix(marker, 256);
  return text.rfind(kMarkerHeading, 0) == 0 && text.find("\ntoken ") != std::string::npos;
}

void CreateMarker(const fs::path& dir) {
  const std::string text = std::string(kMarkerHeading) + "token " + report::fs_ops::RandomToken() +
                           "\nThis folder is a result store of smc_repro (docs/result_store.md): it "
                           "may be removed whole, or pruned with `smc_repro store prune`.\n";
  try {
    report::fs_ops::WriteFileSynced(dir / kMarkerName, text);
  } catch (const report::OutputIoError&) {
    if (!IsOwnMarker(dir / kMarkerName)) throw;  // another run made it meanwhile: fine
  }
  report::fs_ops::SyncFolder(dir);
}

std::string EntryText(const std::string& key, std::string_view payload) {
  std::string text(kMagic);
  text += "key " + key + "\nbytes " + std::to_string(payload.size()) + "\nsha256 " +
          Sha256Hex(payload) + "\n\n";
  text.append(payload);
  return text;
}

// "" when `text` is a whole entry of `key`, otherwise what is wrong with it.
std::string CheckEntry(const std::string& text, const std::string& key, std::string* payload) {
  if (text.rfind(kMagic, 0) != 0) return "it does not start with the store's entry heading";
  const std::size_t end = text.find("\n\n");
  if (end == std::string::npos) return "its header is cut short";
  const std::string header = text.substr(kMagic.size(), end + 1 - kMagic.size());
  const std::string expected_key = "key " + key + "\n";
  if (header.rfind(expected_key, 0) != 0) return "it is the entry of another key";
  const std::size_t bytes_at = header.find("bytes ");
  const std::size_t sha_at = header.find("sha256 ");
  if (bytes_at == std::string::npos || sha_at == std::string::npos) return "its header is incomplete";
  std::uint64_t bytes = 0;
  try {
    bytes = std::stoull(header.substr(bytes_at + 6));
  } catch (const std::exception&) {
    return "its length is not a number";
  }
  const std::string digest = header.substr(sha_at + 7, 64);
  const std::size_t body = end + 2;
  if (text.size() - body != bytes)
    return "it holds " + std::to_string(text.size() - body) + " bytes where its header says " +
           std::to_string(bytes) + " (a torn write)";
  payload->assign(text, body, std::string::npos);
  if (Sha256Hex(*payload) != digest) return "its content does not match its digest";
  return "";
}

bool ProcessRuns(long pid) { return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

std::string Reason() { return std::strerror(errno); }

}  // namespace

bool IsKey(std::string_view key) {
  return key.size() == 64 &&
         std::all_of(key.begin(), key.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

Store Store::Open(const std::string& dir) {
  const fs::path root(dir);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(root, ec);
  if (fs::exists(st) && !fs::is_directory(fs::status(root, ec)))
    throw StoreRefused(dir + ": expected a result-store folder (--store), got a file");
  if (!fs::exists(st)) {
    report::fs_ops::CreateFolders(root);
    CreateMarker(root);
  } else if (!IsOwnMarker(root / kMarkerName)) {
    if (fs::exists(root / kMarkerName, ec))
      throw StoreRefused(dir + ": its .smc-store is not the marker of a result store of this tool; "
                         "expected a result-store folder (--store), an empty folder or a new path");
    if (!fs::is_empty(root, ec))
      throw StoreRefused(dir + ": a folder of other files, not a result store of this tool (it has no "
                         ".smc-store marker); give --store an empty folder or a new path");
    CreateMarker(root);
  }
  report::fs_ops::CreateFolders(root / "entries");
  report::fs_ops::CreateFolders(root / "tmp");
  return Store(fs::absolute(root).lexically_normal().string());
}

std::string Store::EntryPath(const std::string& key) const {
  return (fs::path(dir_) / "entries" / key.substr(0, 2) / key).string();
}

std::optional<std::string> Store::Get(const std::string& key, std::string* problem) const {
  if (problem) problem->clear();
  if (!IsKey(key)) return std::nullopt;
  const std::string path = EntryPath(key);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (!fs::exists(st)) return std::nullopt;
  std::string why;
  std::string payload;
  if (!fs::is_regular_file(st)) {
    why = "it is not a plain file";
  } else {
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    why = in.bad() ? "it cannot be read (" + Reason() + ")" : CheckEntry(text, key, &payload);
  }
  if (!why.empty()) {
    if (problem) *problem = "the store's entry " + path + " cannot be used: " + why + "; it is recomputed";
    return std::nullopt;
  }
  utimensat(AT_FDCWD, path.c_str(), nullptr, 0);  // last used: now (best effort)
  return payload;
}

std::string Store::Put(const std::string& key, std::string_view payload) const {
  if (!IsKey(key)) return "not a store key: " + key;
  const fs::path final_path(EntryPath(key));
  fs::path tmp;
  try {
    tmp = fs::path(dir_) / "tmp" / (key + "." + std::to_string(getpid()) + "." + report::fs_ops::RandomToken());
    report::fs_ops::CreateFolders(final_path.parent_path());
    report::fs_ops::WriteFileSynced(tmp, EntryText(key, payload));
  } catch (const std::exception& e) {
    std::error_code ec;
    if (!tmp.empty() && fs::exists(tmp, ec)) fs::remove(tmp, ec);  // our own O_EXCL temporary
    return e.what();
  }
  if (std::rename(tmp.c_str(), final_path.c_str()) != 0) {
    const std::string why = tmp.string() + " -> " + final_path.string() + ": " + Reason();
    std::error_code ec;
    fs::remove(tmp, ec);
    return why;
  }
  try {
    report::fs_ops::SyncFolder(final_path.parent_path());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

PruneResult Store::Prune(const PruneOptions& options) const {
  PruneResult result;
  struct Item {
    fs::path path;
    fs::file_time_type used;
    std::uint64_t bytes;
  };
  std::vector<Item> items;
  const auto now = fs::file_time_type::clock::now();
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(fs::path(dir_) / "entries", ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const fs::path p = it->path();
    if (!IsKey(p.filename().string()) || ReadPrefix(p, kMagic.size()) != kMagic) {
      ++result.foreign_left;  // not an entry this tool wrote: left alone
      continue;
    }
    items.push_back({p, fs::last_write_time(p, ec), static_cast<std::uint64_t>(fs::file_size(p, ec))});
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.used > b.used; });
  std::uint64_t total = 0;
  for (const Item& item : items) {
    const double age_days = std::chrono::duration<double>(now - item.used).count() / 86400.0;
    const bool too_old = options.keep_days >= 0.0 && age_days > options.keep_days;
    const bool over_cap = options.max_bytes > 0 && total + item.bytes > options.max_bytes;
    if ((too_old || over_cap) && fs::remove(item.path, ec)) {
      ++result.entries_removed;
      result.bytes_removed += item.bytes;
    } else {
      ++result.entries_kept;
      result.bytes_kept += item.bytes;
      total += item.bytes;
    }
  }
  for (auto it = fs::directory_iterator(fs::path(dir_) / "tmp", ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t dot = name.find('.');
    const std::size_t dot2 = dot == std::string::npos ? dot : name.find('.', dot + 1);
    const bool ours = IsKey(name.substr(0, dot)) && dot2 != std::string::npos &&
                      ReadPrefix(it->path(), kMagic.size()) == kMagic.substr(0, std::min<std::size_t>(
                          kMagic.size(), static_cast<std::size_t>(fs::file_size(it->path(), ec))));
    long pid = 0;
    try {
      pid = ours ? std::stol(name.substr(dot + 1, dot2 - dot - 1)) : 0;
    } catch (const std::exception&) {
      pid = 0;
    }
    if (ours && pid > 0 && !ProcessRuns(pid) && fs::remove(it->path(), ec)) {
      ++result.temporaries_removed;
    } else if (!ours) {
      ++result.foreign_left;
    }
  }
  return result;
}

}  // namespace smc::store
