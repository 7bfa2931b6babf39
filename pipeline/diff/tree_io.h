#pragma once
// Reading a report tree for the diff: its files, and its files' text and JSON.
// Every failure is bad input (InputError naming the file).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace smc::diff {

// Every regular file under `dir`, relative to it with '/' separators, sorted.
std::vector<std::string> ListFiles(const std::string& dir);

std::string ReadFile(const std::filesystem::path& path);

// InputError (file, "json", line, "valid JSON (...)") on a syntax error.
nlohmann::json ParseJson(const std::filesystem::path& path);

}  // namespace smc::diff
