#include "pipeline/scenario/control_laws_spec.h"

#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/scenario.h"

namespace smc::scenario {

template <>
ControlLawsSpec ParseSpec<ControlLawsSpec>(const Scenario& header, YamlMap& root) {
  if (header.reference_file.empty())
    root.Fail("reference", "the reference file with the printed laws");
  YAML::Node list = root.Raw("designs");
  if (!list.IsSequence() || list.size() == 0) root.Fail("designs", "a list of designs");
  ControlLawsSpec spec;
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap d(list[i], root.file(), "designs[" + std::to_string(i) + "]");
    DesignCase c;
    c.name = d.String("name");
    c.equations = d.String("equations");
    c.law.planes = ParsePlanes(d);
    c.law.integral = d.Bool("integral");
    const int n = c.law.integral ? 5 : 4;
    const int m = static_cast<int>(c.law.planes.size());
    YamlMap law = d.Map("law");
    c.law.spec = ParseLaw(law, n, m, false);
    c.law.phi.assign(m, 1.0);
    c.law.eta.assign(m, 0.0);
    c.law.delta_max_rad = header.model.delta_max_rad;
    c.printed = d.String("printed");
    c.tolerance_percent = d.Number("tolerance_percent");
    d.Finish();
    spec.designs.push_back(c);
  }
  return spec;
}

}  // namespace smc::scenario
