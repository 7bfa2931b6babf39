#include "pipeline/report/atomic_fs.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "pipeline/report/report_dir.h"

namespace smc::report::fs_ops {
namespace {

[[noreturn]] void Fail(const std::string& what, const fs::path& path, int err) {
  throw OutputIoError("cannot " + what + " " + path.string() + ": " + std::strerror(err));
}

// fsync and close; a failure of either is the write's.
void SyncAndClose(int fd, const fs::path& path) {
  if (fsync(fd) != 0) {
    const int err = errno;
    close(fd);
    Fail("write", path, err);
  }
  if (close(fd) != 0) Fail("write", path, errno);
}

}  // namespace

bool WriteAll(int fd, std::string_view text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) {
      errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

int CreateAndWrite(const fs::path& path, const std::string& content) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) Fail("create", path, errno);
  if (!WriteAll(fd, content)) {
    const int err = errno;
    close(fd);
    Fail("write", path, err);
  }
  return fd;
}

void WriteFileSynced(const fs::path& path, const std::string& content) {
  SyncAndClose(CreateAndWrite(path, content), path);
}

void WriteFilesSynced(const std::vector<FileToWrite>& files,
                      const std::function<void()>& after_each_write) {
  std::vector<int> open_fds;  // of files[0 .. open_fds.size())
  try {
    for (const FileToWrite& f : files) {
      open_fds.push_back(CreateAndWrite(f.path, *f.content));
      // Only a hint (write-back starts now); a file system without it still syncs below.
      sync_file_range(open_fds.back(), 0, 0, SYNC_FILE_RANGE_WRITE);
      after_each_write();
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
      const int fd = open_fds[i];
      open_fds[i] = -1;
      SyncAndClose(fd, files[i].path);
    }
  } catch (...) {
    for (const int fd : open_fds)
      if (fd >= 0) close(fd);
    throw;
  }
}

void SyncFolder(const fs::path& dir) {
  const int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) Fail("open folder", dir, errno);
  const int rc = fsync(fd);
  const int err = errno;
  close(fd);
  if (rc != 0 && err != EINVAL) Fail("sync folder", dir, err);
}

void CreateFolders(const fs::path& dir) {
  for (fs::path p = dir; !p.empty() && p != p.root_path(); p = p.parent_path()) {
    std::error_code ec;
    const auto st = fs::status(p, ec);
    if (fs::exists(st) && !fs::is_directory(st))
      throw OutputRefused("output path " + dir.string() + ": " + p.string() +
                          " exists and is not a folder");
    if (fs::is_directory(st)) break;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputIoError("cannot create folder " + dir.string() + ": " + ec.message());
}

FolderLock::FolderLock(const fs::path& dir) {
  fd_ = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) Fail("open folder", dir, errno);
  if (flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  if (errno != EWOULDBLOCK) Fail("lock folder", dir, errno);
  std::cerr << "waiting for another smc_repro writing into " << dir.string() << "\n";
  while (flock(fd_, LOCK_EX) != 0)
    if (errno != EINTR) Fail("lock folder", dir, errno);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock
}

void Exchange(const fs::path& from, const fs::path& to, const fs::path& aside) {
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS) Fail("replace", to, errno);
  // The file system has no atomic exchange: move the old one aside into the temporary
  // (owned_temporary.h), from which the next run restores it if this one is killed before
  // the second rename.
  if (rename(to.c_str(), aside.c_str()) != 0) Fail("replace", to, errno);
  if (rename(from.c_str(), to.c_str()) != 0) {
    const int err = errno;
    rename(aside.c_str(), to.c_str());
    Fail("replace", to, err);
  }
}

void RenameNoReplace(const fs::path& from, const fs::path& to) {
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS) Fail("create", to, errno);
  std::error_code ec;
  if (fs::exists(to, ec)) Fail("create", to, EEXIST);
  if (rename(from.c_str(), to.c_str()) != 0) Fail("create", to, errno);
}

void StopPoint(const char* step) {
  const char* want = std::getenv("SMC_TEST_STOP_AT");
  if (want == nullptr || std::strcmp(want, step) != 0) return;
  std::fprintf(stderr, "smc test hook: stopped at %s\n", step);
  std::fflush(stderr);
  raise(SIGSTOP);
}

}  // namespace smc::report::fs_ops
