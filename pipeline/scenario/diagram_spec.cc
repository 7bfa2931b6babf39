#include "pipeline/scenario/diagram_spec.h"

#include <filesystem>

#include "pipeline/scenario/simulation_spec.h"

namespace smc::scenario {

DiagramSpec ParseDiagramSpec(const Scenario& s) {
  YamlMap root(s.extra, s.file, "");
  for (const char* key : {"name", "kind", "description", "model", "reference"})
    if (root.Has(key)) root.Raw(key);  // read by LoadScenario
  YamlMap m = root.Map("diagram");
  DiagramSpec d;
  d.figure = m.Integer("figure");
  if (d.figure <= 0) m.Fail("figure", "a positive figure number");
  d.title = m.String("title");
  const std::string of = m.String("of");
  d.of_file = (std::filesystem::path(s.file).parent_path() / of).lexically_normal().string();
  if (!std::filesystem::exists(d.of_file))
    m.Fail("of", "an existing scenario file, '" + d.of_file + "' is missing");
  auto drawn = std::make_shared<Scenario>(LoadScenario(d.of_file));
  if (drawn->kind != "simulation" && drawn->kind != "approach")
    m.Fail("of", "a scenario of kind simulation or approach, '" + of + "' is of kind " + drawn->kind);
  if (m.Has("run")) {
    d.run = m.Integer("run");
    const int runs = drawn->kind == "simulation" ? int(ParseSimulationSpec(*drawn).runs.size()) : 1;
    if (d.run < 0 || d.run >= runs)
      m.Fail("run", "a run index from 0 to " + std::to_string(runs - 1) + " of '" + of + "'");
  }
  d.of = std::move(drawn);
  m.Finish();
  root.Finish();
  return d;
}

}  // namespace smc::scenario
