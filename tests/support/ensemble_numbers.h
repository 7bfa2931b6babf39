// The numbers of an ensemble report folder, for tests that compare two runs: every member line,
// the aggregates and the table (provenance, execution and wall times are allowed to differ).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/run_repro.h"

namespace smc::test_support {

inline std::string EnsembleReportNumbers(const std::filesystem::path& report) {
  const auto j = nlohmann::json::parse(ReadWhole(report / "result.json"));
  return ReadWhole(report / "members.jsonl") + j.at("ensemble").dump() + ReadWhole(report / "table.csv");
}

}  // namespace smc::test_support
