#include "models/model_loader.h"

#include "pipeline/common/strict_yaml.h"

namespace smc {

SuboffModel LoadModel(const std::string& path) {
  YamlMap root(LoadYamlFile(path), path, "");
  SuboffModel m;
  m.source_file = path;
  m.name = root.String("name");
  m.speed_ft_s = root.Number("speed_ft_s");
  if (m.speed_ft_s <= 0.0) root.Fail("speed_ft_s", "a positive speed in ft/s");
  m.A = root.Matrix("A", 4, 4);
  m.B = root.Matrix("B", 4, 2);
  m.delta_max_rad = root.Number("delta_max_rad");
  if (m.delta_max_rad <= 0.0) root.Fail("delta_max_rad", "a positive plane limit in rad");

  YamlMap so = root.Map("second_order");
  m.second_order.g1_ft_per_rad2 = so.Number("g1_ft_per_rad2");
  m.second_order.c1_per_rad = so.Number("c1_per_rad");
  m.second_order.g2_per_rad = so.Number("g2_per_rad");
  m.second_order.c2_per_ft = so.Number("c2_per_ft");
  m.second_order.source = so.String("source");
  so.Finish();

  m.disturbance_inertia = root.Matrix("disturbance_inertia", 2, 2);
  if (std::abs(m.disturbance_inertia.determinant()) < 1e-12)
    root.Fail("disturbance_inertia", "an invertible 2x2 matrix");

  YamlMap trim = root.Map("trim");
  m.trim_shift_lever_ft = trim.Number("shift_lever_ft");
  trim.Finish();

  YamlMap hull = root.Map("hull");
  m.hull.length_over_diameter = hull.Number("length_over_diameter");
  m.hull.bow_end_fraction = hull.Number("bow_end_fraction");
  m.hull.parallel_end_fraction = hull.Number("parallel_end_fraction");
  m.hull.water_density_slug_ft3 = hull.Number("water_density_slug_ft3");
  m.hull.gravity_ft_s2 = hull.Number("gravity_ft_s2");
  if (!(m.hull.bow_end_fraction > 0 && m.hull.bow_end_fraction < m.hull.parallel_end_fraction &&
        m.hull.parallel_end_fraction < 1))
    hull.Fail("bow_end_fraction", "0 < bow_end_fraction < parallel_end_fraction < 1");
  hull.Finish();

  root.Finish();
  return m;
}

}  // namespace smc
