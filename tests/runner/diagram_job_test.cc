// Block diagrams drawn from what runs (pipeline/diagram/): the loops of the chapter's scenarios,
// built by their own stages, have the blocks of their composition; Figure 27's report carries PNG,
// SVG and DOT; a simulation report with two variants carries one diagram per distinct loop; a
// diagram scenario that points at the wrong kind is an input error naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "pipeline/common/input_error.h"
#include "pipeline/diagram/loop_diagram.h"
#include "pipeline/periscope/approach.h"
#include "pipeline/runner/diagram_job.h"
#include "pipeline/runner/simulation_job.h"
#include "pipeline/scenario/periscope_spec.h"
#include "pipeline/scenario/scenario.h"
#include "tests/runner/reduced_scenarios.h"

namespace smc::runner {
namespace {

std::string Scenario(const std::string& name) {
  return std::string(SMC_SOURCE_ROOT) + "/scenarios/" + name;
}

std::vector<diagram::LoopDiagram> LoopsOf(const std::string& name) {
  const PreparedFigure f = PrepareFigure(scenario::LoadScenario(Scenario(name)));
  EXPECT_TRUE(f.ok) << f.message;
  std::vector<diagram::LoopDiagram> loops;
  for (const PreparedRun& r : f.runs) loops.push_back(diagram::DescribeLoop(r.problem));
  return loops;
}

const std::string* FileOf(const JobOutput& o, const std::string& name) {
  for (const auto& [n, content] : o.files.files())
    if (n == name) return &content;
  return nullptr;
}

TEST(DiagramJob, TheChaptersSimulationsHaveTheBlocksOfTheirComposition) {
  for (const auto& d : LoopsOf("figure28.yaml")) {  // basic: no feedforward, no filter
    EXPECT_TRUE(d.Has("surface") && d.Has("switching") && d.Has("disturbance"));
    EXPECT_FALSE(d.Has("feedforward") || d.Has("filter") || d.Has("integral"));
  }
  int constant = 0, gain = 0;
  for (const auto& d : LoopsOf("figure30.yaml")) {  // feedforward: exactly one block
    const auto ids = d.BlockIds();
    EXPECT_EQ(std::count(ids.begin(), ids.end(), "feedforward"), 1);
    EXPECT_FALSE(d.Has("filter") || d.Has("integral"));
    constant += d.Find("feedforward")->equations == "Eq. 190";
    gain += d.Find("feedforward")->equations == "Eq. 191-193";
  }
  EXPECT_EQ(constant, 5);  // feedforward_nonlinear runs
  EXPECT_EQ(gain, 2);      // the two feedforward_linear runs
  for (const auto& d : LoopsOf("figure32.yaml")) {  // integral: the integral state
    EXPECT_TRUE(d.Has("integral"));
    EXPECT_FALSE(d.Has("feedforward"));
  }
}

TEST(DiagramJob, TheApproachHasWavesTrimAndTheDepthStep) {
  const scenario::Scenario s = scenario::LoadScenario(Scenario("figure35.yaml"));
  const scenario::ApproachScenario& a = s.Spec<scenario::ApproachScenario>();
  // Unit wave-force scales (the report uses the calibrated ones): the blocks do not depend on it.
  const periscope::SeaCase sea = periscope::MakeSeaCase(s.model, a.sea_case);
  const periscope::BuiltScheme b = periscope::BuildApproach(s.model, sea, a.design, a.approach);
  ASSERT_TRUE(b.ok()) << b.message;
  const diagram::LoopDiagram d = diagram::DescribeLoop(b.problem);
  for (const char* id : {"waves", "suction", "trim", "loads", "surface", "limit"}) EXPECT_TRUE(d.Has(id)) << id;
  EXPECT_FALSE(d.Has("filter") || d.Has("integral") || d.Has("disturbance"));
  EXPECT_NE(d.Find("trim")->math.find("H = 25 klb"), std::string::npos);
  EXPECT_NE(d.Find("command")->math.find("140 ft, 50 ft from t = 20 s"), std::string::npos);
}

TEST(DiagramJob, Figure27ReportCarriesPngSvgDotAndTheBlockMap) {
  const JobOutput o = RunJob(scenario::LoadScenario(Scenario("figure27.yaml")));
  ASSERT_FALSE(o.solver_failures) << o.markdown;
  const std::string* png = FileOf(o, "figure27.png");
  ASSERT_NE(png, nullptr);
  EXPECT_EQ(png->substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  ASSERT_NE(FileOf(o, "figure27.svg"), nullptr);
  const std::string* dot = FileOf(o, "figure27.dot");
  ASSERT_NE(dot, nullptr);
  EXPECT_NE(dot->find("Figure 27. SIMULINK model sliding mode controller"), std::string::npos);
  EXPECT_EQ(o.figures, std::vector<std::string>{"figure27.png"});
  const std::string* md = FileOf(o, "table.md");
  ASSERT_NE(md, nullptr);
  EXPECT_NE(md->find("| Sliding surface | σ = Sᵀ e | Eq. 186 | Sliding mode Control Law |"), std::string::npos)
      << *md;
  const auto& blocks = o.result.at("diagram").at("blocks");
  EXPECT_EQ(o.result.at("diagram").at("drawn_from").at("run"), 3);
  EXPECT_TRUE(std::none_of(blocks.begin(), blocks.end(), [](const auto& b) { return b.at("id") == "integral"; }));
  const std::string* json = FileOf(o, "result.json");
  ASSERT_NE(json, nullptr);
  const nlohmann::json written = nlohmann::json::parse(*json);
  EXPECT_TRUE(written.contains("provenance") && written.contains("scenario"));
  EXPECT_NE(md->find("| Plane limit | \\|δ\\| ≤ 0.4 rad | Eq. 188 | delta |"), std::string::npos) << *md;
}

TEST(DiagramJob, OneDiagramPerDistinctLoopOfASimulationReport) {
  const PreparedFigure f = PrepareFigure(scenario::LoadScenario(Scenario("figure30.yaml")));
  ASSERT_TRUE(f.ok) << f.message;
  JobOutput o;
  AddLoopDiagrams(o, f, "figure30");
  std::vector<std::string> names;
  for (const auto& [n, content] : o.files.files()) names.push_back(n);
  EXPECT_EQ(names, (std::vector<std::string>{"diagram.dot", "diagram.svg", "diagram_feedforward_linear.dot",
                                             "diagram_feedforward_linear.svg"}));
  EXPECT_NE(o.markdown.find("[diagram.svg](diagram.svg)"), std::string::npos);
}

TEST(DiagramJob, DrawingAScenarioOfAnotherKindIsAnInputError) {
  const std::string root = SMC_SOURCE_ROOT;
  const auto path = test_support::WriteScenario(
      "smc_diagram_job_test", "bad_diagram.yaml",
      "name: bad_diagram\nkind: block_diagram\ndescription: x\nmodel: " + root +
          "/models/suboff_6kt.yaml\ndiagram:\n  figure: 27\n  title: t\n  of: " + root +
          "/scenarios/table13.yaml\n");
  try {
    scenario::LoadScenario(path.string());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "diagram.of");
    EXPECT_NE(std::string(e.what()).find("kind simulation or approach"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace smc::runner
