#pragma once
// The low-level steps of an atomic report commit (report_dir.h explains the protocol):
// durable writes, a lock on a folder, the atomic exchange and the test hook that stops the
// process between the steps (the temporaries and their proof: owned_temporary.h).
// Every failure the system reports is an OutputIoError naming the path and the reason.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace smc::report::fs_ops {
namespace fs = std::filesystem;

// Writes all of `text` at `fd`'s position (again after EINTR or a short write); false, with
// errno set, on a failure (EIO when write() returns 0).
bool WriteAll(int fd, std::string_view text);

// Creates `path` (O_EXCL, 0644) and writes all of `content`; returns the open descriptor.
// A failure closes it and throws OutputIoError naming the path and the reason.
int CreateAndWrite(const fs::path& path, const std::string& content);

// Creates `path` (O_EXCL), writes all of `content`, fsyncs and closes it.
void WriteFileSynced(const fs::path& path, const std::string& content);

// The files of a report, written durably together: each is created (O_EXCL) and written
// in full, and its write-back is started at once (sync_file_range); once all are written,
// each is fsync'ed and closed. Every file is fsync'ed before this returns, as with
// WriteFileSynced, but the file system writes them in one go, instead of one journal commit
// after another (figure28's report: 8 fsyncs, 4 ms in a row). `after_each_write` runs after
// each file is written (the test hook's "temp_partial").
struct FileToWrite {
  fs::path path;
  const std::string* content;
};
void WriteFilesSynced(const std::vector<FileToWrite>& files,
                      const std::function<void()>& after_each_write);

// fsync of a folder (makes renames and new entries in it durable).
void SyncFolder(const fs::path& dir);

// Creates the folder and its parents; a component that exists and is not a folder is an
// OutputRefused (bad output path), any other failure an OutputIoError.
void CreateFolders(const fs::path& dir);

// An exclusive flock() on a folder for the lifetime of the object (blocks; says on
// stderr that it waits when another process holds it).
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Atomically swaps `from` and `to` (both exist): renameat2(RENAME_EXCHANGE). Where the file
// system has none, `to` is moved to `aside` (inside the temporary of owned_temporary.h)
// and `from` renamed to `to`: then `aside` holds the old one.
void Exchange(const fs::path& from, const fs::path& to, const fs::path& aside);
// rename() that refuses to replace an existing `to` (renameat2 RENAME_NOREPLACE).
void RenameNoReplace(const fs::path& from, const fs::path& to);

// Test hook: stops the process (SIGSTOP) when SMC_TEST_STOP_AT equals `step`.
void StopPoint(const char* step);

}  // namespace smc::report::fs_ops
