#include "pipeline/scenario/diagram_spec.h"

#include <filesystem>

#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/scenario.h"

namespace smc::scenario {

template <>
DiagramSpec ParseSpec<DiagramSpec>(const Scenario& s, YamlMap& root) {
  YamlMap m = root.Map("diagram");
  DiagramSpec d;
  d.figure = m.Integer("figure");
  if (d.figure <= 0) m.Fail("figure", "a positive figure number");
  d.title = m.String("title");
  const std::string of = m.String("of");
  d.of_file = (std::filesystem::path(s.file).parent_path() / of).lexically_normal().string();
  if (!std::filesystem::exists(d.of_file))
    m.Fail("of", "an existing scenario file, '" + d.of_file + "' is missing");
  auto drawn = std::make_shared<Scenario>(LoadReferencedScenario(d.of_file, m, "of"));
  if (drawn->kind() != Kind::kSimulation && drawn->kind() != Kind::kApproach)
    m.Fail("of", "a scenario of kind simulation or approach, '" + of + "' is of kind " +
                     ToString(drawn->kind()));
  if (m.Has("run")) {
    d.run = m.Integer("run");
    const int runs = drawn->kind() == Kind::kSimulation
                         ? int(drawn->Spec<SimulationSpec>().runs.size()) : 1;
    if (d.run < 0 || d.run >= runs)
      m.Fail("run", "a run index from 0 to " + std::to_string(runs - 1) + " of '" + of + "'");
  }
  d.of = std::move(drawn);
  m.Finish();
  return d;
}

}  // namespace smc::scenario
