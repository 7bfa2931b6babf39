#include "pipeline/scenario/gain_audit_spec.h"

#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/scenario.h"

namespace smc::scenario {

template <>
AuditSpec ParseSpec<AuditSpec>(const Scenario& header, YamlMap& root) {
  if (header.reference_file.empty())
    root.Fail("reference", "the reference file with the printed surfaces");
  YamlMap map = root.Map("audit");
  AuditSpec a;
  a.tables = map.Strings("tables");
  for (const auto& t : a.tables)
    if (t != "table15" && t != "table16" && t != "table17")
      map.Fail("tables", "a list drawn from table15, table16, table17, got '" + t + "'");
  a.K_tolerance_percent = map.Number("K_tolerance_percent");
  a.eigenvalue_tolerance = map.Number("eigenvalue_tolerance");
  map.Finish();
  return a;
}

}  // namespace smc::scenario
