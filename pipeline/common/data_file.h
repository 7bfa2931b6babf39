#pragma once
// Reading back a file this tool wrote and a user hands it again (a shard or checkpoint of an
// ensemble, a replicate shard, a report's result.json for `diff`): only a regular file is
// read, never a FIFO, a device or a socket (which could hang or never end), and only up to
// a stated size.
#include <cstdint>
#include <string>
#include <string_view>

namespace smc {

// The whole file. InputError (exit status 2) naming `path` and `key` when it is missing, a
// folder, not a regular file (checked before and after it is opened, without blocking),
// larger than `max_bytes`, or unreadable (with the system's reason).
std::string ReadDataFile(const std::string& path, std::uint64_t max_bytes, const std::string& key);

// The byte at which the nesting of arrays and objects in a JSON text (brackets outside
// strings) first exceeds `limit`, or npos: for refusing a text before a recursive walk of it
// (nlohmann's dump, copy and comparison recurse; its parser and destructor do not).
std::size_t JsonTooDeepAt(std::string_view text, std::size_t limit);
inline constexpr std::size_t kMaxJsonDepth = 256;

}  // namespace smc
