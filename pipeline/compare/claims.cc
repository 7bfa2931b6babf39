// Claims of the chapter, thesis against reproduction (claims.h).
#include "pipeline/compare/claims.h"

#include <cmath>

namespace smc::compare {

const char* ToString(ClaimVerdict verdict) {
  switch (verdict) {
    case ClaimVerdict::kAgrees: return "agrees";
    case ClaimVerdict::kDiffers: return "DIFFERS";
    case ClaimVerdict::kNotChecked: return "not checked";
  }
  return "?";
}

bool ComparesCases(ClaimKind kind) {
  return kind == ClaimKind::kBeamHarderThanHead || kind == ClaimKind::kSeaState4HarderThan3;
}

ClaimVerdict JudgeClaim(std::optional<bool> thesis, std::optional<bool> reproduced) {
  if (!thesis || !reproduced) return ClaimVerdict::kNotChecked;
  return *thesis == *reproduced ? ClaimVerdict::kAgrees : ClaimVerdict::kDiffers;
}

std::optional<bool> Below(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return std::nullopt;
  return a < b;
}

ClaimCount CountClaims(const std::vector<Claim>& claims, bool over_realisations) {
  ClaimCount n;
  for (const Claim& c : claims) {
    if (!c.counted) continue;
    const ClaimVerdict v = JudgeClaim(c.thesis, over_realisations ? c.over_realisations : c.reproduced);
    if (v == ClaimVerdict::kNotChecked) {
      ++n.not_checked;
      continue;
    }
    ++n.total;
    n.agree += v == ClaimVerdict::kAgrees;
  }
  return n;
}

}  // namespace smc::compare
