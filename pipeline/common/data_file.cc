#include "pipeline/common/data_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "pipeline/common/input_error.h"
#include "pipeline/common/input_log.h"

namespace smc {
namespace {

std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string Bytes(std::uint64_t n) {
  return n >= (1ull << 30) && n % (1ull << 30) == 0 ? std::to_string(n >> 30) + " GiB"
         : n >= (1ull << 20) && n % (1ull << 20) == 0 ? std::to_string(n >> 20) + " MiB"
                                                       : std::to_string(n) + " bytes";
}

}  // namespace

std::string ReadDataFile(const std::string& path, std::uint64_t max_bytes, const std::string& key) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw InputError(path, key, 0, std::string("a readable file (") + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw InputError(path, key, 0, "a regular file, got " + KindOf(st.st_mode));
  // O_NONBLOCK: should it have become a FIFO since, open does not wait for a writer.
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) throw InputError(path, key, 0, std::string("a readable file (") + std::strerror(errno) + ")");
  std::string text;
  try {
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
      throw InputError(path, key, 0, "a regular file, got " + KindOf(st.st_mode));
    if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
      throw InputError(path, key, 0, "a file of at most " + Bytes(max_bytes) + " (it has " +
                                         std::to_string(st.st_size) + " bytes)");
    text.resize(static_cast<std::size_t>(st.st_size));
    std::size_t done = 0;
    while (true) {
      if (done == text.size()) {
        if (text.size() >= max_bytes) {  // full: one byte more is one too many
          char extra = 0;
          if (read(fd, &extra, 1) > 0)
            throw InputError(path, key, 0, "a file of at most " + Bytes(max_bytes) + " (it grew past it)");
          break;
        }
        text.resize(std::min<std::uint64_t>(max_bytes, text.size() + 65536));  // it grew
      }
      const ssize_t n = read(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw InputError(path, key, 0, std::string("a readable file (") + std::strerror(errno) + ")");
      if (n == 0) break;
      done += static_cast<std::size_t>(n);
    }
    text.resize(done);
  } catch (...) {
    close(fd);
    throw;
  }
  close(fd);
  NoteInputRead(path, text);  // a dependency of what reads it (input_log.h)
  return text;
}

std::size_t JsonTooDeepAt(std::string_view text, std::size_t limit) {
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t at = 0; at < text.size(); ++at) {
    const char c = text[at];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if ((c == '[' || c == '{') && ++depth > limit) {
      return at;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

}  // namespace smc
