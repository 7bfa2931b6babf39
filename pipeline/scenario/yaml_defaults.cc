#include "pipeline/scenario/yaml_defaults.h"

namespace smc::scenario {
namespace {

template <class T>
void Default(YamlMap& map, const std::string& key, const T& value) {
  if (map.Has(key)) return;
  YAML::Node node = map.node();  // a handle on the document's node, not a copy
  node[key] = value;
}

}  // namespace

int IntegerOr(YamlMap& map, const std::string& key, int fallback) {
  Default(map, key, fallback);
  return map.Integer(key);
}

std::string ChoiceOr(YamlMap& map, const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback) {
  Default(map, key, fallback);
  return map.Choice(key, allowed);
}

std::vector<double> VectorOr(YamlMap& map, const std::string& key, const std::vector<double>& fallback) {
  if (!map.Has(key)) {
    YAML::Node node = map.node();
    YAML::Node list(YAML::NodeType::Sequence);
    for (double v : fallback) list.push_back(v);
    node[key] = list;
  }
  return map.Vector(key, fallback.size());
}

YamlMap MapOr(YamlMap& map, const std::string& key) {
  if (!map.Has(key)) {
    YAML::Node node = map.node();
    node[key] = YAML::Node(YAML::NodeType::Map);
  }
  return map.Map(key);
}

}  // namespace smc::scenario
