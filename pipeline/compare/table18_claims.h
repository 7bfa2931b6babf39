#pragma once
// The chapter's claims about Table 18 (optimised RMS depth error of three sliding mode and
// three full-state schemes in four sea cases) and about Tables 15-17, as a list of Claims
// (claims.h) built from the published and reproduced numbers, in the order the report
// prints them:
//   1. per case, per law variant: the full-state row's RMS is below the sliding mode row's;
//   2. per row: beam seas harder than head (RMS(ssN_head) < RMS(ssN_beam), N = 3, 4) and
//      sea state 4 harder than 3 (RMS(ss3_h) < RMS(ss4_h), h = head, beam), where those
//      cases are present (found by sea state and heading, SeaCase);
//   3. per sliding mode row and case: optimisation lowers the RMS (Tables 15-17 print the
//      initial and the optimised RMS); over realisations, the mean of the paired ratio
//      RMS(optimised) / RMS(initial) is below 1;
//   4. the same for the full-state rows as self-checks (not counted: no initial RMS printed);
//   5. per sliding mode row that claims it (Tables 16-17) and case: the mean depth error is
//      removed, |mean depth - z_cmd| <= tolerance.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/compare/claims.h"

namespace smc::compare {

inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

// One scheme (a row of Table 18) in one sea case. NaN or empty: the number is missing
// (not printed, a failed run, no realisations).
struct SchemeResult {
  double published_rms_ft = kMissing;     // Table 18
  double rms_ft = kMissing;               // reproduced, optimised design
  double initial_rms_ft = kMissing;       // reproduced, initial design
  double realisations_rms_ft = kMissing;  // mean over the realisations, optimised design
  std::optional<double> realisations_paired_ratio;  // mean of RMS(optimised) / RMS(initial)
  std::optional<double> mean_depth_ft;               // reproduced, optimised design
  std::optional<double> realisations_mean_depth_ft;  // mean over the realisations
  // Tables 15-17 (sliding mode rows): printed initial and optimised RMS, optimised mean depth.
  std::optional<double> published_initial_rms_ft, published_optimised_rms_ft;
  std::optional<double> published_mean_depth_ft;
};

// A law variant's two rows: the full-state row and the sliding mode row, each per case.
struct VariantRows {
  std::string name;  // basic | feedforward | integral
  std::string full_state_label, sliding_mode_label;
  bool claims_mean_depth = false;  // its sliding mode table claims |mean - z_cmd| <= tolerance
  double z_cmd_ft = 0.0;           // commanded depth of that table's reporting protocol
  std::vector<SchemeResult> full_state, sliding_mode;  // one per case, in case order
};

// A sea case as the claims read it: its name (the claims' `where` for a claim in one case),
// and its sea state and heading, which the claims across cases dispatch on (never the name).
enum class Heading { kHead, kBeam };
const char* ToString(Heading heading);  // head | beam

struct SeaCase {
  std::string name;                // e.g. ss3_head
  int sea_state = 3;
  std::optional<Heading> heading;  // none: neither head nor beam seas (no claim across headings)
};

struct Table18Results {
  std::vector<SeaCase> cases;         // in case order
  std::vector<VariantRows> variants;  // in printed order
  double mean_depth_tolerance_ft = 0.0;
};

std::vector<Claim> Table18Claims(const Table18Results& results);

}  // namespace smc::compare
