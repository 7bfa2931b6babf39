#pragma once
// The report forms of Tables 13-14 (comparison.h's fields as text): the critical-gain and
// steady-state tables with their flags, the rounding note, the modes prose, and the
// result.json forms of the rows and of the comparison. Every verdict printed here is a field
// of steady::Comparison; these functions only word it. The job
// (runner/steady_state_job.cc) solves, compares and stores.
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/control/control_law.h"
#include "pipeline/steady_state/comparison.h"

namespace smc::steady {

// result.json "steady_state": critical gains, law, disturbance and every solved row (a failed
// row carries its status, never numbers).
nlohmann::json SteadyJson(const ControlLaw& law, const Request& request, const Result& result);

// result.json "steady_state.comparison": eta_crit, then every cell, with flags and intervals.
nlohmann::json ComparisonJson(const Comparison& cmp, const RoundingResult& rounding);

// The steady-state table (table.csv): one row per compared cell.
std::string CellsCsv(const Comparison& cmp, const RoundingResult& rounding);

// table.md's body: both tables, the rounding note and how the three modes are computed.
// `tolerance_percent` is the as-printed cells' tolerance the prose quotes.
std::string SteadyMarkdown(const Comparison& cmp, const RoundingResult& rounding,
                           double tolerance_percent, const ControlLaw& law,
                           int as_printed_sign_sigma);

// The flag column of a cell: verdict, what explains a difference, where the modes part.
std::string CellFlag(const CellComparison& x);

// The flag column of eta_crit: verdict and its note.
std::string EtaCritFlag(const EtaCritComparison& e);

}  // namespace smc::steady
