// The ensemble scenario kind end to end: parsing and its errors, determinism over thread
// counts and single-member recomputation, the exact JSON round trip, the assembled report.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "pipeline/common/input_error.h"
#include "pipeline/ensemble/aggregate.h"
#include "pipeline/ensemble/bootstrap.h"
#include "pipeline/ensemble/member_json.h"
#include "pipeline/runner/cli_outcome.h"
#include "pipeline/runner/ensemble_job.h"
#include "pipeline/runner/job.h"
#include "pipeline/scenario/ensemble_spec.h"
#include "tests/ensemble/reduced_ensemble.h"

namespace smc::ensemble {
namespace {

using test_support::ReducedEnsembleYaml;
using test_support::TempDir;
using test_support::WriteFile;

scenario::Scenario Load(const std::string& name, const std::string& yaml) {
  return scenario::LoadScenario(WriteFile(TempDir(name) / "s.yaml", yaml));
}

std::string Dump(const std::vector<MemberResult>& ms) {
  std::string out;
  for (const auto& m : ms) out += ToJson(m).dump() + "\n";
  return out;
}

TEST(EnsembleJob, SameNumbersOnOneAndTwoThreadsAndAlone) {
  const scenario::Scenario s = Load("threads", ReducedEnsembleYaml(6));
  const scenario::EnsembleSpec spec = s.Spec<scenario::EnsembleSpec>();
  const PreparedEnsemble e = PrepareEnsemble(spec.plan);
  ASSERT_TRUE(e.ok()) << e.Failures();
  const auto one = RunMembers(e, 0, 6, 1);
  const auto two = RunMembers(e, 0, 6, 2);
  EXPECT_EQ(Dump(one), Dump(two));
  EXPECT_EQ(ToJson(RunMember(e, 4)).dump(), ToJson(one[4]).dump());
  // Split ranges give the same members as one range.
  auto a = RunMembers(e, 0, 2, 2), b = RunMembers(e, 2, 6, 1);
  a.insert(a.end(), b.begin(), b.end());
  EXPECT_EQ(Dump(a), Dump(one));
}

TEST(EnsembleJob, NominalCaseMembersAreIdenticalAndSpreadMembersDiffer) {
  const scenario::Scenario s = Load("nominal", ReducedEnsembleYaml(3));
  const PreparedEnsemble e = PrepareEnsemble(s.Spec<scenario::EnsembleSpec>().plan);
  const auto ms = RunMembers(e, 0, 3, 2);
  for (std::size_t d = 0; d < 2; ++d) {
    EXPECT_EQ(ms[0].records[1][d].metrics.rms_about_command_ft,
              ms[2].records[1][d].metrics.rms_about_command_ft);
    EXPECT_NE(ms[0].records[0][d].metrics.rms_about_command_ft,
              ms[2].records[0][d].metrics.rms_about_command_ft);
  }
  // The basic law at twice its critical gain settles on the nominal plant, off z = 0
  // (Eq. 178: the basic law keeps a steady depth error under a moment).
  const MemberMetrics& m = ms[0].records[1][0].metrics;
  EXPECT_FALSE(m.diverged);
  EXPECT_TRUE(m.settled);
  EXPECT_GT(std::abs(m.steady_error_ft), 0.1);
}

TEST(EnsembleJob, MemberJsonRoundTripIsExact) {
  const scenario::Scenario s = Load("json", ReducedEnsembleYaml(2));
  const PreparedEnsemble e = PrepareEnsemble(s.Spec<scenario::EnsembleSpec>().plan);
  const MemberResult m = RunMember(e, 1);
  const MemberResult back = MemberFromJson(nlohmann::json::parse(ToJson(m).dump()));
  EXPECT_EQ(ToJson(back).dump(), ToJson(m).dump());
  for (std::size_t c = 0; c < 2; ++c)
    for (std::size_t d = 0; d < 2; ++d)
      EXPECT_EQ(back.records[c][d].metrics.rms_plane_rate_rad_s, m.records[c][d].metrics.rms_plane_rate_rad_s);
  EXPECT_THROW(MemberFromJson(nlohmann::json::parse(R"({"member": 1})")), std::invalid_argument);
}

TEST(EnsembleJob, ReportFromMembers) {
  const scenario::Scenario s = Load("report", ReducedEnsembleYaml(4));
  const scenario::EnsembleSpec spec = s.Spec<scenario::EnsembleSpec>();
  const PreparedEnsemble e = PrepareEnsemble(spec.plan);
  auto ms = RunMembers(e, 0, 4, 2);
  const runner::JobOutput out = runner::AssembleEnsembleReport(s, spec, e, ms);
  const auto& c0 = out.result["ensemble"]["cases"][0];
  EXPECT_EQ(c0["designs"][0]["probabilities"]["diverged"]["n"], 4);
  EXPECT_EQ(c0["pairs"].size(), 1u);
  EXPECT_NE(out.markdown.find("Paired comparison"), std::string::npos);
  ms.pop_back();  // a member missing from the input: bad input, exit status 2 (not 1, "internal")
  EXPECT_THROW(runner::AssembleEnsembleReport(s, spec, e, ms), InputError);
  EXPECT_EQ(runner::Guarded([&] {
              runner::AssembleEnsembleReport(s, spec, e, ms);
              return 0;
            }),
            runner::kExitBadInput);
  std::swap(ms[0], ms[1]);
  ms.push_back(RunMembers(e, 3, 4, 1).front());
  try {
    runner::AssembleEnsembleReport(s, spec, e, ms);
    ADD_FAILURE() << "misplaced members were assembled";
  } catch (const InputError& err) {
    EXPECT_EQ(err.key(), "ensemble.members");
    EXPECT_NE(std::string(err.what()).find("member 0 at position 0, found 1"), std::string::npos) << err.what();
  }
}

// The design diagrams are drawn on the nominal plant of the case named by diagram_case (the
// first case by default, written into resolved), never picked by position.
TEST(EnsembleJob, DiagramsShowTheNamedCase) {
  std::string yaml = ReducedEnsembleYaml(2);
  const std::string moment = "    - label: nominal\n      disturbance: {F_d: 0.0, M_d: 0.001}";
  ASSERT_NE(yaml.find(moment), std::string::npos);
  yaml.replace(yaml.find(moment), moment.size(), "    - label: nominal\n      disturbance: {F_d: 0.05, M_d: 0.0}");
  auto dot_of = [](const scenario::Scenario& s) {
    const scenario::EnsembleSpec spec = s.Spec<scenario::EnsembleSpec>();
    const PreparedEnsemble e = PrepareEnsemble(spec.plan);
    const runner::JobOutput out = runner::AssembleEnsembleReport(s, spec, e, RunMembers(e, 0, 2, 1));
    for (const auto& [name, content] : out.files.files())
      if (name == "diagram_basic.dot") return content;
    ADD_FAILURE() << "no diagram_basic.dot";
    return std::string();
  };
  const scenario::Scenario first = Load("diagram_first", yaml);
  EXPECT_EQ(first.Spec<scenario::EnsembleSpec>().diagram_case, "spread");
  EXPECT_EQ(first.resolved()["ensemble"]["diagram_case"], "spread");
  EXPECT_NE(dot_of(first).find("M_d = 0.001 rad/s²"), std::string::npos);
  const std::string designs = "  designs:\n";
  std::string named = yaml;
  named.insert(named.find(designs), "  diagram_case: nominal\n");
  const std::string dot = dot_of(Load("diagram_named", named));
  EXPECT_NE(dot.find("F_d = 0.05 ft/s², M_d = 0 rad/s²"), std::string::npos) << dot;
  std::string unknown = yaml;
  unknown.insert(unknown.find(designs), "  diagram_case: beam\n");
  try {
    Load("diagram_unknown", unknown);
    ADD_FAILURE() << "an unknown diagram_case was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("diagram_case"), std::string::npos) << e.what();
  }
}

// Bootstrap intervals (docs/robustness.md) beside the exact quantile intervals: in result.json,
// table.csv and table.md; the RMS's bootstrap interval of the mean brackets its mean.
TEST(EnsembleJob, ReportCarriesBootstrapIntervals) {
  const scenario::Scenario s = Load("bootstrap", ReducedEnsembleYaml(8));
  const scenario::EnsembleSpec spec = s.Spec<scenario::EnsembleSpec>();
  const PreparedEnsemble e = PrepareEnsemble(spec.plan);
  const runner::JobOutput out = runner::AssembleEnsembleReport(s, spec, e, RunMembers(e, 0, 8, 2));
  const auto& rms = out.result["ensemble"]["cases"][0]["designs"][0]["metrics"]["rms_about_command_ft"];
  ASSERT_TRUE(rms.contains("bootstrap95")) << rms.dump();
  EXPECT_EQ(rms["bootstrap95"]["resamples"], kBootstrapResamples);
  EXPECT_LE(rms["bootstrap95"]["mean"][0].get<double>(), rms["mean"].get<double>());
  EXPECT_GE(rms["bootstrap95"]["mean"][1].get<double>(), rms["mean"].get<double>());
  EXPECT_NE(out.markdown.find("sd [bootstrap 95 %]"), std::string::npos);
}

std::string ReadText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Speed (docs/robustness.md): members per second per core in result.json's provenance and as
// table.md's last line; two runs of one ensemble differ in it, and smc_repro diff, which
// never compares a timing, finds the two reports equal.
TEST(EnsembleJob, SpeedIsInTheProvenanceAndNeverCompared) {
  const scenario::Scenario s = Load("speed", ReducedEnsembleYaml(3));
  const std::filesystem::path root = TempDir("speed-trees");
  for (const char* tree : {"a", "b"}) runner::RunJob(s).files.Commit((root / tree / "r").string());
  const nlohmann::json a = nlohmann::json::parse(ReadText(root / "a" / "r" / "result.json"));
  const nlohmann::json& prov = a["provenance"];
  ASSERT_TRUE(prov.contains("members_per_second_per_core")) << prov.dump();
  EXPECT_GT(prov["members_per_second_per_core"].get<double>(), 0.0);
  EXPECT_NEAR(prov["member_runs_per_second_per_core"].get<double>(),
              prov["members_per_second_per_core"].get<double>() * 4.0,  // 2 cases x 2 designs
              1e-9 * prov["member_runs_per_second_per_core"].get<double>());
  const std::string sentence = prov["ensemble_speed"].get<std::string>();
  EXPECT_NE(ReadText(root / "a" / "r" / "table.md").find(sentence), std::string::npos);
  EXPECT_FALSE(a.contains("execution"));
  const std::string cmd = std::string(SMC_REPRO_BIN) + " diff " + (root / "a").string() + " " +
                          (root / "b").string() + " > " + (root / "diff.log").string() + " 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << ReadText(root / "diff.log");
}

// Block diagrams (pipeline/diagram/): one per design, drawn from the loop the members run; the sliding
// mode design has its surface and switching term, the state-feedback baseline has neither.
TEST(EnsembleJob, ReportCarriesOneDiagramPerDesignFromTheMembersLoop) {
  const scenario::Scenario s = Load("diagrams", ReducedEnsembleYaml(2));
  const scenario::EnsembleSpec& spec = s.Spec<scenario::EnsembleSpec>();
  const PreparedEnsemble e = PrepareEnsemble(spec.plan);
  const runner::JobOutput out = runner::AssembleEnsembleReport(s, spec, e, RunMembers(e, 0, 2, 1));
  std::map<std::string, std::string> files;
  for (const auto& [name, content] : out.files.files()) files[name] = content;
  ASSERT_TRUE(files.count("diagram_basic.svg") && files.count("diagram_basic.dot"));
  ASSERT_TRUE(files.count("diagram_LQR.svg") && files.count("diagram_LQR.dot"));
  EXPECT_NE(files["diagram_basic.dot"].find("Sliding surface"), std::string::npos);
  EXPECT_EQ(files["diagram_LQR.dot"].find("Sliding surface"), std::string::npos);
  EXPECT_NE(files["diagram_LQR.dot"].find("Constant disturbance"), std::string::npos);
  EXPECT_NE(out.markdown.find("[diagram_basic.svg](diagram_basic.svg)"), std::string::npos);
  const sim::Problem p = MemberProblem(e.plan, e.designs[0][0], NominalPlant(e.plan, e.plan.cases[0]));
  EXPECT_EQ(p.model.A, spec.plan.nominal.A);
}

// Claims: a verdict from where the Wilson interval lies against the threshold. On the
// nominal case (no spread) the basic law never diverges: 4 of 4 gives [0.510, 1].
TEST(EnsembleJob, ClaimVerdictsFollowTheWilsonInterval) {
  const std::string claims = R"(  claims:
    - {text: "t", quantity: not_diverged, at_least: 0.5, designs: [basic]}
    - {text: "u", quantity: not_diverged, at_least: 0.9, designs: [basic]}
)";
  const scenario::Scenario s = Load("claims", ReducedEnsembleYaml(4) + claims);
  const scenario::EnsembleSpec spec = s.Spec<scenario::EnsembleSpec>();
  const PreparedEnsemble e = PrepareEnsemble(spec.plan);
  const runner::JobOutput out = runner::AssembleEnsembleReport(s, spec, e, RunMembers(e, 0, 4, 2));
  const auto& c = out.result["ensemble"]["claims"];
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0]["rows"][1]["case"], "nominal");
  EXPECT_EQ(c[0]["rows"][1]["verdict"], "holds");
  EXPECT_EQ(c[1]["rows"][1]["verdict"], "undecided");
  EXPECT_NE(out.markdown.find("undecided at 4 members"), std::string::npos);
  // The three figures, each with its CSV.
  std::vector<std::string> names;
  for (const auto& [name, content] : out.files.files()) names.push_back(name);
  for (const char* f : {"ens_test_ecdf.png", "ens_test_probabilities.csv", "ens_test_convergence.png"})
    EXPECT_NE(std::find(names.begin(), names.end(), f), names.end()) << f;
  EXPECT_THROW(Load("claims_bad", ReducedEnsembleYaml(4) + "  claims:\n    - {text: t, quantity: settled, "
                                                         "at_least: 0.5, designs: [nope]}\n"),
               InputError);
}

struct BadCase {
  std::string name, spread, key, expected;
};

class BadSpread : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadSpread, NamesKeyAndExpectation) {
  const BadCase& c = GetParam();
  try {
    Load("bad_" + c.name, ReducedEnsembleYaml(2, c.spread));
    FAIL() << c.spread;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Spreads, BadSpread,
    ::testing::Values(BadCase{"negative", "blanket: -0.1", "ensemble.cases[0].spread.blanket", "negative"},
                      BadCase{"too_wide", "blanket: 0.5", "ensemble.cases[0].spread.blanket", "wider than"},
                      BadCase{"entry_too_wide", "A: [[0, 0, 0, 0], [0, 0, 0.4, 0]]", "ensemble.cases[0].spread.A",
                              "A[1][2]"},
                      BadCase{"blanket_and_entries", "blanket: 0.1, A: [[0, 0, 0, 0], [0, 0, 0, 0]]",
                              "ensemble.cases[0].spread.blanket", "not both"},
                      BadCase{"wrong_size", "B: [[0, 0]]", "ensemble.cases[0].spread.B", ""}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; });

}  // namespace
}  // namespace smc::ensemble
