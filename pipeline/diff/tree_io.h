#pragma once
// Reading a report tree for the diff: its files, and its files' text and JSON.
// Every failure is bad input (InputError naming the file).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace smc::diff {

// The top-level folder of a report tree that holds committed studies (reports/studies/: the
// full-size replicate study of docs/periscope_depth.md, and the like). `reproduce` never writes it, so the
// diff skips it on both sides (docs/report_diff.md "Studies").
inline constexpr const char* kStudiesFolder = "studies";

// Every regular file under `dir`, relative to it with '/' separators, sorted; the top-level
// `studies/` folder is left out (a `studies` folder deeper down is not), and so are the
// report markers `.smc-report` (bookkeeping: the list of the folder's files, which the
// diff compares one by one; docs/report_diff.md).
std::vector<std::string> ListFiles(const std::string& dir);

// A regular file of at most kMaxDiffedFileBytes (common/data_file.h: a FIFO or a device is
// refused, never read).
inline constexpr std::uint64_t kMaxDiffedFileBytes = 1ull << 30;
std::string ReadFile(const std::filesystem::path& path);

// InputError (file, "json", line, what) on a syntax error, a number beyond the range of a
// double (1e999999), or nesting deeper than kMaxJsonDepth (common/data_file.h).
nlohmann::json ParseJson(const std::filesystem::path& path);

}  // namespace smc::diff
