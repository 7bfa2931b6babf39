#pragma once
// GroupOf (sea_score.h): the template, included at the end of sea_score.h.
#include <cmath>
#include <vector>

namespace smc::periscope {

template <class Keep>
SeaGroup GroupOf(const std::vector<SeaCell>& cells, Keep&& keep) {
  SeaGroup g;
  double log_sum = 0.0, abs_sum = 0.0, worst_value = -1.0;
  int ran = 0;
  bool rms = false;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const SeaCell& c = cells[i];
    if (!keep(c)) continue;
    ++g.cells;
    rms = c.rms();
    if (c.failed) {
      ++g.failed;
      continue;
    }
    ++ran;
    const double v = c.rms() ? std::log(c.factor) : std::abs(c.difference);
    if (c.rms()) log_sum += v; else abs_sum += v;
    if (v > worst_value) {
      worst_value = v;
      g.worst = static_cast<int>(i);
    }
    if (c.inside_spread) ++g.inside_spread; else ++g.misses;
  }
  if (ran > 0) {
    if (rms) g.geomean_factor = std::exp(log_sum / ran);
    else g.mean_abs_difference = abs_sum / ran;
  }
  return g;
}

}  // namespace smc::periscope
