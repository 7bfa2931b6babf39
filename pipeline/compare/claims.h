#pragma once
// Qualitative claims of the chapter ("the full-state law does better", "beam seas are
// harder") checked on the published numbers and on the reproduced ones.
//
// A claim is a yes/no statement evaluated twice: on the thesis's printed numbers and on the
// reproduction's (and, optionally, on the means over sea realisations). It agrees when both
// sides give the same answer; it is not checked when either side is missing (a cell the OCR
// lost, a failed solve), and then it is kept out of the count.
#include <optional>
#include <string>
#include <vector>

namespace smc::compare {

enum class ClaimVerdict { kAgrees, kDiffers, kNotChecked };
const char* ToString(ClaimVerdict verdict);  // agrees | DIFFERS | not checked

ClaimVerdict JudgeClaim(std::optional<bool> thesis, std::optional<bool> reproduced);

// a < b, or unknown when either is not finite (NaN marks a missing number).
std::optional<bool> Below(double a, double b);

// What a claim states (table18_claims.h lists them): the kind, never the prose, classifies it.
enum class ClaimKind {
  kOther,                     // a claim of no kind below (e.g. the approach's)
  kFullStateBelowSlidingMode, // in one case, the full-state row's RMS below the sliding mode row's
  kBeamHarderThanHead,        // across cases: RMS(head) < RMS(beam) in one sea state
  kSeaState4HarderThan3,      // across cases: RMS(sea state 3) < RMS(sea state 4) in one heading
  kOptimisationLowers,        // in one case, the optimised RMS below the initial
  kMeanDepthRemoved,          // in one case, |mean depth - command| <= tolerance
};
// True for the kinds that compare two sea cases (which a per-case calibration can decide by its
// scales rather than by the seas).
bool ComparesCases(ClaimKind kind);

struct Claim {
  std::string what;   // the statement, e.g. "beam seas harder than head (full_state)"
  std::string where;  // the case (or sea state, or heading) it is checked in
  std::optional<bool> thesis, reproduced, over_realisations;
  bool counted = true;  // false: a self-check of the pipeline, not a claim of the chapter
  ClaimKind kind = ClaimKind::kOther;
};

struct ClaimCount {
  int agree = 0, total = 0, not_checked = 0;  // total: checked claims (agree + differ)
};

// Over the counted claims: the thesis against the reproduction, or against the means over
// realisations (over_realisations = true).
ClaimCount CountClaims(const std::vector<Claim>& claims, bool over_realisations);

}  // namespace smc::compare
