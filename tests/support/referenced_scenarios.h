#pragma once
// A test's copy of a shipped scenario, written into a folder of the test's own, still names the
// scenarios it takes parts from by paths relative to its folder (sea_from, sources,
// calibration.score.approach_from, summary_from: scenarios/README.md). CopyReferencedScenarios
// reads those names from the copy and copies each named scenario, and what that one names in
// turn, from beside the original to beside the copy, so that the copy loads as the original
// does. `edit` (optional) rewrites each copied text (absolute model paths, a reduced size).
// Nothing is overwritten: a scenario already beside the copy (the copy itself, one the test
// wrote, one copied before) is kept; a name that leaves the folder ("..") is refused.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace smc::test_support {

using ScenarioTextEdit = std::function<std::string(std::string)>;

// The values of every key `sources` or `*_from` that name a .yaml file, anywhere in `node`.
inline void CollectScenarioNames(const YAML::Node& node, std::vector<std::string>* names) {
  auto names_scenarios = [](const std::string& key) {
    return key == "sources" || (key.size() > 5 && key.compare(key.size() - 5, 5, "_from") == 0);
  };
  auto add = [names](const YAML::Node& v) {
    if (!v.IsScalar()) return;
    const std::string s = v.as<std::string>();
    if (s.size() > 5 && s.compare(s.size() - 5, 5, ".yaml") == 0) names->push_back(s);
  };
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (names_scenarios(kv.first.as<std::string>())) {
        add(kv.second);
        if (kv.second.IsSequence())
          for (const auto& e : kv.second) add(e);
      } else {
        CollectScenarioNames(kv.second, names);
      }
    }
  } else if (node.IsSequence()) {
    for (const auto& e : node) CollectScenarioNames(e, names);
  }
}

inline void CopyReferencedScenarios(const std::filesystem::path& original,
                                    const std::filesystem::path& copy,
                                    const ScenarioTextEdit& edit = {},
                                    std::set<std::filesystem::path>* done = nullptr) {
  namespace fs = std::filesystem;
  std::set<fs::path> own;
  if (done == nullptr) done = &own;
  done->insert(fs::absolute(copy).lexically_normal());
  std::vector<std::string> names;
  CollectScenarioNames(YAML::LoadFile(copy.string()), &names);
  for (const std::string& name : names) {
    if (fs::path(name).is_absolute()) continue;  // already resolves wherever the copy is
    for (const auto& part : fs::path(name))
      if (part == "..") throw std::runtime_error("a scenario named outside its folder: " + name);
    const fs::path from = original.parent_path() / name;
    const fs::path to = fs::absolute(copy.parent_path() / name).lexically_normal();
    if (done->count(to)) continue;
    if (!fs::exists(to)) {  // else one the test wrote there (or an earlier copy): kept
      std::ifstream in(from);
      if (!in) throw std::runtime_error("cannot read the referenced scenario " + from.string());
      std::string text(std::istreambuf_iterator<char>(in), {});
      if (edit) text = edit(text);
      fs::create_directories(to.parent_path());
      std::ofstream out(to);
      out << text;
      out.close();
      if (!out) throw std::runtime_error("cannot write " + to.string());
    }
    CopyReferencedScenarios(from, to, edit, done);  // what it names in turn
  }
}

}  // namespace smc::test_support
