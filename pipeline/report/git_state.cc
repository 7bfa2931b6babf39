// In-process reading of a git checkout: HEAD, the index (format: git's
// Documentation/gitformat-index.txt, versions 2-4) and blob ids (nettle SHA-1).
#include "pipeline/report/git_state.h"

#include <nettle/sha1.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace smc::report {
namespace {

std::optional<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

bool IsHexId(const std::string& s) {
  return s.size() == 40 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

std::string ToHex(const uint8_t* bytes, std::size_t n) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex(2 * n, '0');
  for (std::size_t i = 0; i < n; ++i) {
    hex[2 * i] = kDigits[bytes[i] >> 4];
    hex[2 * i + 1] = kDigits[bytes[i] & 15];
  }
  return hex;
}

std::string Absolute(const std::string& base, const std::string& path) {
  return !path.empty() && path[0] == '/' ? path : base + "/" + path;
}

struct GitDirs {
  std::string git_dir;     // HEAD and index live here (a worktree's own folder)
  std::string common_dir;  // refs and packed-refs live here
};

std::optional<GitDirs> FindGitDirs(const std::string& root) {
  const std::string dot_git = root + "/.git";
  struct stat st{};
  if (stat(dot_git.c_str(), &st) != 0) return std::nullopt;
  GitDirs d;
  if (S_ISDIR(st.st_mode)) {
    d.git_dir = dot_git;
  } else {  // a worktree or submodule: "gitdir: <path>"
    const auto text = ReadFile(dot_git);
    if (!text || text->rfind("gitdir: ", 0) != 0) return std::nullopt;
    d.git_dir = Absolute(root, Trimmed(text->substr(8)));
  }
  const auto common = ReadFile(d.git_dir + "/commondir");
  d.common_dir = common ? Absolute(d.git_dir, Trimmed(*common)) : d.git_dir;
  return d;
}

// The id a ref names: "HEAD" in git_dir, others loose in common_dir or in packed-refs.
std::optional<std::string> ResolveRef(const GitDirs& d, std::string ref) {
  for (int depth = 0; depth < 5; ++depth) {
    std::optional<std::string> text =
        ReadFile((ref == "HEAD" ? d.git_dir : d.common_dir) + "/" + ref);
    if (!text) {
      const auto packed = ReadFile(d.common_dir + "/packed-refs");
      if (!packed) return std::nullopt;
      std::istringstream lines(*packed);
      for (std::string line; std::getline(lines, line);)
        if (line.size() > 41 && line[40] == ' ' && line.substr(41) == ref)
          text = line.substr(0, 40);
      if (!text) return std::nullopt;
    }
    const std::string value = Trimmed(*text);
    if (value.rfind("ref: ", 0) != 0) return IsHexId(value) ? std::optional(value) : std::nullopt;
    ref = value.substr(5);
  }
  return std::nullopt;
}

bool UnderPaths(const std::string& path, const std::vector<std::string>& paths) {
  for (const std::string& p : paths)
    if (path == p || (path.size() > p.size() && path.compare(0, p.size(), p) == 0 &&
                      path[p.size()] == '/'))
      return true;
  return false;
}

uint32_t Be32(const uint8_t* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

struct IndexEntry {
  uint32_t ctime_s, ctime_ns, mtime_s, mtime_ns, ino, mode, size;
  std::string id_hex, path;
  int stage;
  bool assume_valid, skip_worktree, intent_to_add;
};

struct Index {
  std::vector<IndexEntry> entries;
  std::string unsupported;  // non-empty: why this reader cannot use the index
};

// Parses the entries; extensions other than a split or sparse index are irrelevant here.
Index ParseIndex(const std::string& bytes) {
  Index index;
  const auto* data = reinterpret_cast<const uint8_t*>(bytes.data());
  const std::size_t size = bytes.size();
  if (size < 12 + 20 || std::memcmp(data, "DIRC", 4) != 0) return {{}, "no index signature"};
  const uint32_t version = Be32(data + 4), count = Be32(data + 8);
  if (version < 2 || version > 4) return {{}, "index version " + std::to_string(version)};
  std::size_t at = 12;
  const std::size_t end = size - 20;  // trailing checksum
  std::string previous;
  for (uint32_t i = 0; i < count; ++i) {
    if (at + 62 > end) return {{}, "truncated index"};
    const uint8_t* e = data + at;
    IndexEntry ie{Be32(e), Be32(e + 4), Be32(e + 8), Be32(e + 12), Be32(e + 20), Be32(e + 24),
                  Be32(e + 36), ToHex(e + 40, 20), {}, 0, false, false, false};
    const unsigned flags = unsigned(e[60]) << 8 | e[61];
    ie.stage = (flags >> 12) & 3;
    ie.assume_valid = flags & 0x8000;
    std::size_t name_at = at + 62;
    if (flags & 0x4000) {
      if (version < 3 || name_at + 2 > end) return {{}, "bad extended index flags"};
      const unsigned extended = unsigned(data[name_at]) << 8 | data[name_at + 1];
      ie.skip_worktree = extended & 0x4000;
      ie.intent_to_add = extended & 0x2000;
      name_at += 2;
    }
    if (version == 4) {  // path = previous minus N trailing bytes, plus a suffix
      std::size_t strip = data[name_at] & 127;
      while (data[name_at] & 128) {
        if (++name_at >= end) return {{}, "truncated index"};
        strip = ((strip + 1) << 7) | (data[name_at] & 127);
      }
      ++name_at;
      if (strip > previous.size()) return {{}, "bad index path compression"};
      const auto* nul = static_cast<const uint8_t*>(std::memchr(data + name_at, 0, end - name_at));
      if (nul == nullptr) return {{}, "truncated index"};
      ie.path = previous.substr(0, previous.size() - strip) +
                std::string(reinterpret_cast<const char*>(data + name_at), nul - (data + name_at));
      at = (nul - data) + 1;
    } else {
      const auto* nul = static_cast<const uint8_t*>(std::memchr(data + name_at, 0, end - name_at));
      if (nul == nullptr) return {{}, "truncated index"};
      ie.path.assign(reinterpret_cast<const char*>(data + name_at), nul - (data + name_at));
      at += ((name_at - at) + ie.path.size() + 8) & ~std::size_t{7};  // NUL-padded to 8 bytes
    }
    previous = ie.path;
    index.entries.push_back(std::move(ie));
  }
  while (at + 8 <= end) {  // extensions: signature, size, data
    if (std::memcmp(data + at, "link", 4) == 0) return {{}, "split index"};
    if (std::memcmp(data + at, "sdir", 4) == 0) return {{}, "sparse index"};
    at += 8 + Be32(data + at + 4);
  }
  return index;
}

// Blob id of a file's content or of a symlink's target, as `git hash-object` gives it.
std::optional<std::string> BlobId(const std::string& file, bool symlink) {
  std::optional<std::string> content;
  if (symlink) {
    char target[4096];
    const ssize_t n = readlink(file.c_str(), target, sizeof target);
    if (n < 0) return std::nullopt;
    content = std::string(target, n);
  } else {
    content = ReadFile(file);
  }
  if (!content) return std::nullopt;
  const std::string header = "blob " + std::to_string(content->size());
  sha1_ctx ctx;
  sha1_init(&ctx);
  sha1_update(&ctx, header.size() + 1, reinterpret_cast<const uint8_t*>(header.c_str()));
  sha1_update(&ctx, content->size(), reinterpret_cast<const uint8_t*>(content->data()));
  uint8_t digest[SHA1_DIGEST_SIZE];
  sha1_digest(&ctx, sizeof digest, digest);
  return ToHex(digest, sizeof digest);
}

bool StatMatches(const IndexEntry& e, const struct stat& st) {
  return uint32_t(st.st_mtim.tv_sec) == e.mtime_s && uint32_t(st.st_mtim.tv_nsec) == e.mtime_ns &&
         uint32_t(st.st_ctim.tv_sec) == e.ctime_s && uint32_t(st.st_ctim.tv_nsec) == e.ctime_ns &&
         uint32_t(st.st_size) == e.size && uint32_t(st.st_ino) == e.ino;
}

// True when the work-tree file differs from its index entry (git's unstaged change).
bool WorkTreeDiffers(const std::string& root, const IndexEntry& e, const struct stat& index_st) {
  if (e.assume_valid || e.skip_worktree || (e.mode & 0170000) == 0160000) return false;
  struct stat st{};
  const std::string file = root + "/" + e.path;
  if (lstat(file.c_str(), &st) != 0) return true;  // deleted
  const bool symlink = (e.mode & 0170000) == 0120000;
  if (symlink != S_ISLNK(st.st_mode)) return true;
  if (!symlink && ((e.mode & 0100) != 0) != ((st.st_mode & S_IXUSR) != 0)) return true;
  const bool racy = e.mtime_s > uint32_t(index_st.st_mtim.tv_sec) ||
                    (e.mtime_s == uint32_t(index_st.st_mtim.tv_sec) &&
                     e.mtime_ns >= uint32_t(index_st.st_mtim.tv_nsec));
  if (StatMatches(e, st) && !racy) return false;
  const auto id = BlobId(file, symlink);
  return !id || *id != e.id_hex;
}

}  // namespace

std::optional<HeadTreeSnapshot> ReadHeadTreeSnapshot(const std::string& path) {
  const auto text = ReadFile(path);
  if (!text) return std::nullopt;
  std::istringstream lines(*text);
  HeadTreeSnapshot s;
  if (!std::getline(lines, s.revision) || !IsHexId(s.revision)) return std::nullopt;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    // "<mode> <type> <id>\t<path>"; a quoted path (unusual characters) is not decoded.
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos || tab + 1 >= line.size() || line[tab + 1] == '"') return std::nullopt;
    std::istringstream fields(line.substr(0, tab));
    std::string mode, type, id;
    if (!(fields >> mode >> type >> id) || !IsHexId(id)) return std::nullopt;
    s.entries.push_back({static_cast<unsigned>(std::stoul(mode, nullptr, 8)), id, line.substr(tab + 1)});
  }
  std::sort(s.entries.begin(), s.entries.end(),
            [](const TreeEntry& a, const TreeEntry& b) { return a.path < b.path; });
  return s;
}

GitState ReadGitState(const std::string& root, const std::vector<std::string>& paths,
                      const std::optional<HeadTreeSnapshot>& snapshot) {
  GitState g;
  const auto dirs = FindGitDirs(root);
  if (!dirs) return g;
  const auto head = ResolveRef(*dirs, "HEAD");
  if (!head) return g;
  g.revision = *head;
  g.status = GitState::Status::kNeedsGit;
  if (!snapshot) return g.why = "no record of HEAD's tree", g;
  if (snapshot->revision != *head) return g.why = "HEAD moved since the last build", g;
  const std::string index_file = dirs->git_dir + "/index";
  struct stat index_st{};
  const auto bytes = ReadFile(index_file);
  if (!bytes || stat(index_file.c_str(), &index_st) != 0) return g.why = "no index", g;
  const Index index = ParseIndex(*bytes);
  if (!index.unsupported.empty()) return g.why = index.unsupported, g;
  g.status = GitState::Status::kKnown;
  std::vector<TreeEntry> staged;
  for (const IndexEntry& e : index.entries) {
    if (!UnderPaths(e.path, paths)) continue;
    if (e.stage != 0 || e.intent_to_add || WorkTreeDiffers(root, e, index_st)) {
      g.dirty = true;
      return g;
    }
    staged.push_back({e.mode, e.id_hex, e.path});
  }
  std::sort(staged.begin(), staged.end(),
            [](const TreeEntry& a, const TreeEntry& b) { return a.path < b.path; });
  g.dirty = staged != snapshot->entries;
  return g;
}

}  // namespace smc::report
