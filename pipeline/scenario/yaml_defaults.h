#pragma once
// Optional scenario keys of the kinds YamlMap has no `...Or` reader for (for the parsers in
// pipeline/scenario/ only), with YamlMap::NumberOr / StringOr / BoolOr's convention: when a
// key is absent its default is written into the YAML node, which shares its data with the
// loaded document, and then read as if the file had it. So `resolved` in result.json (built
// from that document after parsing) shows every default that was used.
#include <string>
#include <vector>

#include "pipeline/common/strict_yaml.h"

namespace smc::scenario {

int IntegerOr(YamlMap& map, const std::string& key, int fallback);
std::string ChoiceOr(YamlMap& map, const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback);
std::vector<double> VectorOr(YamlMap& map, const std::string& key, const std::vector<double>& fallback);
// The mapping `key`, created empty when absent (its own keys then take their defaults).
YamlMap MapOr(YamlMap& map, const std::string& key);

}  // namespace smc::scenario
