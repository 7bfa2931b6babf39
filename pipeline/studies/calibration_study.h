#pragma once
// The committed calibration-mode studies (docs/periscope_depth.md, calibration modes), cited by the shipped Table 18.
//
// A study folder (reports/studies/calibration_shared/, calibration_none/) is the output of
// `smc_repro reproduce` on scenarios/variants/calibration_<mode>/ plus study.json
// ({"commit": "...", ...}). Table 18 names them with `calibration_studies: [<folder>, ...]`; its
// report then gives, for every claim that compares cases (beam seas harder than head, sea state 4
// harder than 3), the verdict under its own calibration mode beside the verdict under each study's
// mode, labelled "from the committed study at commit X". The study's claims are judged with the
// same rules (compare::Table18Claims) on the published and reproduced RMS that its own run wrote
// into <folder>/table18/result.json: no simulation is run and nothing is copied from the
// reference file. A folder without study.json (a copy of the scenarios elsewhere) gives a
// sentence, not an error; a study.json or result.json not of that form is bad input naming it.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/compare/claims.h"
#include "pipeline/compare/table18_claims.h"
#include "pipeline/periscope/periscope_case.h"
#include "pipeline/periscope/table_study.h"

namespace smc::studies {

// The two rows of each law variant of Table 18 as keyed in result.json (`comparison.rows[].row`).
struct Table18RowPair {
  const char* name;          // basic | feedforward | integral (compare::VariantRows::name)
  const char* full_state;    // e.g. full_state
  const char* sliding_mode;  // e.g. basic_sliding_mode
};
const std::vector<Table18RowPair>& Table18RowPairs();

// A claim that compares two sea cases (compare::ComparesCases of its kind), counted.
bool IsCrossCaseClaim(const compare::Claim& c);
std::vector<compare::Claim> CrossCaseClaims(const std::vector<compare::Claim>& claims);

struct CalibrationStudy {
  std::string folder;  // as named by the scenario (resolved)
  bool present = false;
  std::string commit;            // study.json
  std::string calibration_mode;  // table18/result.json comparison.calibration_mode
  // Over the cases of its Table 18: how many calibrations met both targets (the cells'
  // calibration_converged).
  periscope::CalibrationCount calibration;
  std::vector<compare::Claim> cross_case;
  compare::ClaimCount count;  // over cross_case, one realisation per case
  // Issue 20: every claim check of the study's Table 18 (comparison.claims_agree / claims_checked)
  // and the structure of its sea (comparison.sea_structure; "baseline" when its report has none).
  int all_agree = 0, all_checked = 0;
  std::string structure = "baseline";
};

// A case as the Table 18 claims read it: its name, sea state and heading (head or beam seas).
compare::SeaCase ClaimSeaCase(const periscope::Case& c);

// The inputs of the claims from a Table 18 result.json (`comparison.rows`): the published and
// reproduced RMS of every row in every case, the cases by their names (periscope::CaseByName).
// Throws nlohmann::json exceptions when not of that form, std::invalid_argument for a case
// that is not one of the chapter's.
compare::Table18Results ClaimInputsFromResult(const nlohmann::json& result);

// The study in `folder` (present = false, nothing read, when it has no study.json).
CalibrationStudy ReadCalibrationStudy(const std::string& folder);

// The claim of `claims` with the same statement and place as `like`; nullptr when none.
const compare::Claim* FindClaim(const std::vector<compare::Claim>& claims, const compare::Claim& like);

}  // namespace smc::studies
