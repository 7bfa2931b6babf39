// A protocol's distribution over replicate searches made from their ratios alone (best seen /
// first draw), for tests of the replicate reports and verdicts (periscope/replicates.h).
#pragma once

#include <vector>

#include "pipeline/periscope/replicates.h"

namespace smc::test_support {

inline periscope::ProtocolDistribution DistributionOfRatios(periscope::SeaPerEvaluation protocol,
                                                            const std::vector<double>& ratios) {
  periscope::ProtocolDistribution d;
  d.protocol = protocol;
  for (double r : ratios) {
    periscope::ReplicateSearch s;
    s.ratio = r;
    d.searches.push_back(s);
  }
  d.ratio = periscope::Summarise(ratios);
  return d;
}

}  // namespace smc::test_support
