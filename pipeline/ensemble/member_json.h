#pragma once
// Exact JSON form of a member's results, for shards, checkpoints and result.json:
// every double is written in nlohmann's shortest round-trip form and read back to the
// same bits, and a non-finite one in report::JsonNumber's encoding ("inf", "-inf"; NaN as
// null, docs/report_diff.md), so a report merged from shards has the same numbers as one
// computed in one process.
#include <nlohmann/json.hpp>

#include "pipeline/ensemble/ensemble.h"

namespace smc::ensemble {

nlohmann::json ToJson(const MemberResult& m);
// Throws std::invalid_argument naming the missing or mistyped field.
MemberResult MemberFromJson(const nlohmann::json& j);

}  // namespace smc::ensemble
