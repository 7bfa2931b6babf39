#pragma once
// The checks strict_yaml.h applies beyond yaml-cpp: what a scenario or model file may be
// (a regular file of bounded size), the shape of its tree (no duplicate key, bounded
// depth and node count, aliases counted as expanded), and what a number looks like.
#include <cstddef>
#include <string>
#include <yaml-cpp/yaml.h>

namespace smc {

inline constexpr int kMaxYamlDepth = 32;               // nested collections
inline constexpr std::size_t kMaxYamlNodes = 200000;   // nodes visited, aliases expanded
inline constexpr std::size_t kMaxInputBytes = 16u << 20;

// The whole file; InputError when it is missing, a folder, not a regular file, larger
// than kMaxInputBytes, or unreadable (with the system's reason).
std::string ReadInputFile(const std::string& path);

// InputError for a duplicate key (naming both lines), a key that is not plain text,
// nesting deeper than kMaxYamlDepth, more than kMaxYamlNodes nodes.
void CheckYamlTree(const YAML::Node& root, const std::string& file);

// Parses a plain YAML 1.2 decimal into *value; returns "" or what was expected and found
// ("a decimal number, got the hexadecimal '0x1p3'", "... out of range ...").
std::string ParseDecimal(const std::string& text, double* value);

}  // namespace smc
