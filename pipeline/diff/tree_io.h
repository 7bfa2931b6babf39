#pragma once
// Reading a report tree for the diff: its files, and its files' text and JSON.
// Every failure is bad input (InputError naming the file).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace smc::diff {

// The top-level folder of a report tree that holds committed studies (reports/studies/: the
// full-size replicate study of issue 11 and the like). `reproduce` never writes it, so the
// diff skips it on both sides (docs/report_diff.md "Studies").
inline constexpr const char* kStudiesFolder = "studies";

// Every regular file under `dir`, relative to it with '/' separators, sorted; the top-level
// `studies/` folder is left out (a `studies` folder deeper down is not), and so are the
// report markers `.smc-report` (bookkeeping: the list of the folder's files, which the
// diff compares one by one; docs/report_diff.md).
std::vector<std::string> ListFiles(const std::string& dir);

std::string ReadFile(const std::filesystem::path& path);

// InputError (file, "json", line, "valid JSON (...)") on a syntax error.
nlohmann::json ParseJson(const std::filesystem::path& path);

}  // namespace smc::diff
