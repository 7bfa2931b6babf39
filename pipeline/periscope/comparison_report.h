#pragma once
// The report forms of Table 18 (comparison_study.h): the optimised RMS of every row in every
// case, published beside reproduced, the same over the realisation spread, the chapter's claims
// and their counts, each built from a field of the study's result in one place. The runner's
// summary job (pipeline/runner/summary_job.cc) only assembles them into the report.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/compare/claims.h"
#include "pipeline/compare/reference.h"
#include "pipeline/compare/table18_claims.h"
#include "pipeline/periscope/comparison_study.h"
#include "pipeline/report/markdown.h"

namespace smc::periscope {

// A row of Table 18 as the report names it.
struct ComparisonRowName {
  std::string key;    // table18.rows key, e.g. full_state, basic_sliding_mode
  std::string label;  // as the report prints it
  Scheme scheme = Scheme::kSmcBasic;
  ObjectiveKind objective = ObjectiveKind::kRmsAboutMean;
};

// The study with its rows' names, its cases and the published cells, read by name.
struct ComparisonView {
  const compare::Reference* ref = nullptr;
  std::vector<ComparisonRowName> rows;
  std::vector<Case> cases;
  const ComparisonStudy* study = nullptr;
  int realisations = 0;  // of the spread; 0: none
  bool spread() const { return realisations > 0; }
  const ComparisonCell& cell(std::size_t r, std::size_t c) const { return study->at(r, c); }
  const OptimisedDesign& at(std::size_t r, std::size_t c) const { return *cell(r, c).optimum.optimum; }
  compare::Printed published(std::size_t r, std::size_t c) const;  // table18.rows.<key>.<case>
  double reproduced(std::size_t r, std::size_t c) const { return cell(r, c).optimised_rms_ft(); }
};

// One law variant of Table 18 as the claims pair it: its two rows, its name, and its table's
// reporting command and number (for the printed cells of Tables 15-17).
struct ClaimVariant {
  std::string name;  // basic | feedforward | integral
  std::size_t full_state_row = 0, sliding_mode_row = 0;
  double z_cmd_ft = 0;
  int table = 0;  // 15, 16, 17
};
// What the claims are checked on (compare/table18_claims.h): every row in every case, beside
// the published cells of Table 18 and of Tables 15-17 (the mean depth only where the scheme
// claims its error removed, ClaimsMeanDepthRemoved).
compare::Table18Results ComparisonClaimInputs(const ComparisonView& t, const std::vector<ClaimVariant>& variants,
                                              double mean_depth_tolerance_ft);

// The table of optimised RMS, published beside reproduced, with a factor per case; its rows
// into `jrows`. `*solver_failed` is set when an optimised design's run failed.
report::Table ReproducedTable(const ComparisonView& t, nlohmann::json& jrows, bool* solver_failed);

// The same designs over the realisation spread (mean +- sd; an empty table without a spread);
// each cell's spread into jrows[r]["cases"][case]["realisation_spread"].
report::Table SpreadTable(const ComparisonView& t, nlohmann::json& jrows);

// The claims table: thesis, reproduced, verdict (and the same over the realisations).
report::Table ClaimsTable(const std::vector<compare::Claim>& claims, bool spread, int m);

// How many claims are self-checks of the rebuilt rows (listed, not counted).
int SelfChecks(const std::vector<compare::Claim>& claims);

// The prose around the tables.
std::string TableProse(const OptimisationSetup& setup, const report::Table& table);
std::string SpreadProse(int realisations, std::uint64_t seed_stride, const report::Table& table);
struct ClaimsSection {
  CalibrationMode mode = CalibrationMode::kPerCase;
  double mean_depth_tolerance_ft = 0;
  int realisations = 0;
  compare::ClaimCount one;                             // one realisation per case
  int self_checks = 0;
  std::optional<compare::ClaimCount> over_realisations;  // with a spread
};
std::string ClaimsProse(const ClaimsSection& s, const report::Table& table);

// One line: the claim counts and the first case's basic pair (rows `sliding_mode` and
// `full_state`), the case named from the data.
std::string ComparisonSummaryLine(const ComparisonView& t, std::size_t sliding_mode, std::size_t full_state,
                                  const compare::ClaimCount& one, const std::optional<compare::ClaimCount>& ens);

}  // namespace smc::periscope
