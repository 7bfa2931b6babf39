// Failure output is clean and deterministic (README.md, exit status). Table 13 under an absurd
// moment (M_d = 1.7e308) makes Ceres fail on an infinite initial guess, and Ceres names
// the parameter block by its address ("ParameterBlock: %p with size 1 has at least one
// invalid value", over several lines). Two runs give byte-identical reports apart from
// provenance; no file holds an address; table cells are one line while result.json keeps
// the full text; stderr is the one error line (no glog).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "tests/cli/cli_helpers.h"

namespace smc::cli_test {
namespace {

TEST(CliFailure, TwoFailingRunsGiveTheSameReportWithoutAddresses) {
  const fs::path dir = Scratch("failure");
  const std::string s = Variant(dir, "table13", "table13", "disturbance: {F_d: 0.0, M_d: 0.001}",
                                "disturbance: {F_d: 0.0, M_d: 1.7e308}");
  ASSERT_FALSE(s.empty());
  std::map<std::string, std::string> reports[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path out = dir / ("r" + std::to_string(i));
    const Result r = Repro("run --scenario " + s + " --out " + out.string(), dir);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: table13: a solver failed: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line, no glog:\n" << r.err;
    reports[i] = Snapshot(out);
    reports[i].erase(".smc-report");
    auto j = nlohmann::json::parse(reports[i]["result.json"]);
    j.erase("provenance");
    reports[i]["result.json"] = j.dump(1);
    reports[i]["table.md"] = WithoutProvenance(reports[i]["table.md"]);
  }
  EXPECT_EQ(reports[0], reports[1]);

  const std::regex address("0x[0-9a-fA-F]{8,}");
  for (const auto& [name, text] : reports[0])
    EXPECT_FALSE(std::regex_search(text, address)) << name;
  // The failure is there: one line per table row, the full (multi-line) text in result.json.
  const std::string& md = reports[0]["table.md"];
  EXPECT_NE(md.find("ParameterBlock: 0x... with size 1 has at least one invalid value. First invalid"),
            std::string::npos);
  std::size_t rows = 0;
  for (std::size_t p = 0; (p = md.find("\n| ", p)) != std::string::npos; ++p) {
    const std::size_t end = md.find('\n', p + 1);
    const std::string line = md.substr(p + 1, end - p - 1);
    EXPECT_EQ(line.back(), '|') << line;
    ++rows;
  }
  EXPECT_GT(rows, 5u);
  EXPECT_NE(reports[0]["result.json"].find("invalid value.\\nFirst invalid value"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smc::cli_test
