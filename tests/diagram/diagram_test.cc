#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "models/model_loader.h"
#include "pipeline/diagram/dot.h"
#include "pipeline/diagram/graphviz.h"
#include "pipeline/diagram/loop_diagram.h"
#include "pipeline/periscope/evaluate.h"
#include "tests/periscope/printed_designs.h"

namespace smc::diagram {
namespace {

const SuboffModel& Model() {
  static const SuboffModel m = LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
  return m;
}

// The stern-plane law of Eq. 186-187 as the simulator takes it (4 states, or 5 with zI).
sim::Problem SternProblem(bool integral, sim::FeedforwardKind feedforward) {
  sim::Problem p;
  p.model = Model();
  const int n = integral ? 5 : 4;
  p.law.planes = {kStern};
  p.law.S = Eigen::MatrixXd::Ones(n, 1);
  p.law.K = Eigen::MatrixXd::Ones(1, n);
  p.law.Ks = Eigen::MatrixXd::Constant(1, 1, -12.0);
  p.law.eta = Eigen::VectorXd::Constant(1, 0.1);
  p.law.phi = Eigen::VectorXd::Ones(1);
  p.feedforward.kind = feedforward;
  p.feedforward.sigma_offset = Eigen::VectorXd::Zero(1);
  p.feedforward.gain = Eigen::MatrixXd::Zero(1, 2);
  p.disturbance = std::make_shared<sim::ConstantDisturbance>(0.0, 0.001);
  return p;
}

const periscope::SeaCase& Sea() {  // ss3_head with its wave field, unit scales
  static const periscope::SeaCase s = [] {
    waves::RealisationOptions ro;
    ro.components = 8;
    return periscope::MakeSeaCase(Model(), periscope::ChapterCases(ro, 1)[0]);
  }();
  return s;
}

sim::Problem PeriscopeProblem(periscope::Scheme scheme) {
  const periscope::BuiltScheme b = periscope::BuildScheme(
      Model(), Sea(), periscope::PrintedInitialDesign(scheme), periscope::Protocol{});
  EXPECT_TRUE(b.ok()) << b.message;
  return b.problem;
}

bool HasSignal(const LoopDiagram& d, const std::string& from, const std::string& to) {
  return std::any_of(d.signals.begin(), d.signals.end(),
                     [&](const Signal& s) { return s.from == from && s.to == to; });
}

TEST(DescribeLoop, BasicSternLawHasNoFeedforwardNoFilterNoIntegral) {
  const LoopDiagram d = DescribeLoop(SternProblem(false, sim::FeedforwardKind::kNone));
  for (const char* id : {"command", "error", "surface", "boundary_layer", "switching", "linear",
                         "control_sum", "limit", "plant", "disturbance"})
    EXPECT_TRUE(d.Has(id)) << id;
  for (const char* id : {"feedforward", "filter", "integral", "waves", "trim", "suction"})
    EXPECT_FALSE(d.Has(id)) << id;
  EXPECT_EQ(d.Find("surface")->equations, "Eq. 186");
  EXPECT_EQ(d.Find("limit")->equations, "Eq. 188");
  EXPECT_EQ(d.Find("plant")->equations, "Eq. 169-173");
  EXPECT_NE(d.Find("disturbance")->math.find("M_d = 0.001"), std::string::npos);
  EXPECT_TRUE(HasSignal(d, "plant", "state"));
  EXPECT_TRUE(HasSignal(d, "state", "error"));
  EXPECT_TRUE(HasSignal(d, "limit", "plant"));
}

TEST(DescribeLoop, SternFeedforwardHasOneFeedforwardBlockIntoTheSurface) {
  const LoopDiagram c = DescribeLoop(SternProblem(false, sim::FeedforwardKind::kConstantOffset));
  ASSERT_TRUE(c.Has("feedforward"));
  EXPECT_EQ(c.Find("feedforward")->equations, "Eq. 190");
  EXPECT_TRUE(HasSignal(c, "feedforward", "surface"));
  EXPECT_FALSE(c.Has("filter"));
  const LoopDiagram g = DescribeLoop(SternProblem(false, sim::FeedforwardKind::kDisturbanceGain));
  EXPECT_EQ(g.Find("feedforward")->equations, "Eq. 191-193");
  EXPECT_TRUE(HasSignal(g, "disturbance", "feedforward"));
  const auto ids = g.BlockIds();
  EXPECT_EQ(std::count(ids.begin(), ids.end(), "feedforward"), 1);
}

TEST(DescribeLoop, SternIntegralHasTheIntegralState) {
  const LoopDiagram d = DescribeLoop(SternProblem(true, sim::FeedforwardKind::kNone));
  ASSERT_TRUE(d.Has("integral"));
  EXPECT_EQ(d.Find("integral")->equations, "Eq. 194");
  EXPECT_EQ(d.Find("surface")->equations, "Eq. 195, 201");
  EXPECT_TRUE(HasSignal(d, "error", "integral"));
  EXPECT_TRUE(HasSignal(d, "integral", "surface"));
  EXPECT_FALSE(d.Has("feedforward"));
}

TEST(DescribeLoop, PeriscopeBasicHasWavesTrimAndBothPlanes) {
  const LoopDiagram d = DescribeLoop(PeriscopeProblem(periscope::Scheme::kSmcBasic));
  for (const char* id : {"trim", "waves", "suction", "loads", "plant", "limit"})
    EXPECT_TRUE(d.Has(id)) << id;
  EXPECT_FALSE(d.Has("disturbance"));
  EXPECT_FALSE(d.Has("filter"));
  EXPECT_FALSE(d.Has("integral"));
  EXPECT_EQ(d.Find("plant")->equations, "Eq. 204-208");
  EXPECT_EQ(d.Find("limit")->equations, "Eq. 213-214");
  EXPECT_NE(d.Find("trim")->math.find("H = 20 klb"), std::string::npos);
  EXPECT_TRUE(HasSignal(d, "state", "waves"));  // the wave loads depend on z and theta
  const auto& s = d.signals;
  const auto planes = std::find_if(s.begin(), s.end(), [](const Signal& x) { return x.to == "plant" && x.from == "limit"; });
  ASSERT_NE(planes, s.end());
  EXPECT_EQ(planes->label, "δ_b, δ_s (rad)");
}

TEST(DescribeLoop, PeriscopeFeedforwardHasTheFilterAndIntegralHasTheState) {
  const LoopDiagram f = DescribeLoop(PeriscopeProblem(periscope::Scheme::kSmcFeedforward));
  ASSERT_TRUE(f.Has("filter"));
  EXPECT_NE(f.Find("filter")->math.find("0.25 rad/s"), std::string::npos);
  EXPECT_TRUE(HasSignal(f, "loads", "filter"));
  EXPECT_TRUE(HasSignal(f, "filter", "feedforward"));
  EXPECT_FALSE(f.Has("integral"));
  const LoopDiagram i = DescribeLoop(PeriscopeProblem(periscope::Scheme::kSmcIntegral));
  EXPECT_TRUE(i.Has("integral"));
  EXPECT_FALSE(i.Has("filter"));
  EXPECT_EQ(i.Find("limit")->equations, "Eq. 232");
}

TEST(DescribeLoop, WhatDoesNotRunIsNotDrawn) {
  // Trim only (no wave field), and a state-feedback law: no waves, no sliding-mode blocks.
  periscope::SeaCase calm{Sea().spec, nullptr};
  periscope::BuiltScheme b = periscope::BuildScheme(
      Model(), calm, periscope::PrintedInitialDesign(periscope::Scheme::kFullState), periscope::Protocol{});
  ASSERT_TRUE(b.ok()) << b.message;
  const LoopDiagram d = DescribeLoop(b.problem);
  EXPECT_TRUE(d.Has("trim"));
  for (const char* id : {"waves", "suction", "surface", "boundary_layer", "switching"})
    EXPECT_FALSE(d.Has(id)) << id;
  // Zero suction scale: the suction block goes, the first-order waves stay.
  periscope::SeaCase no_suction = Sea();
  no_suction.spec.scales = {2.0, 0.0};
  b = periscope::BuildScheme(Model(), no_suction,
                             periscope::PrintedInitialDesign(periscope::Scheme::kSmcBasic), periscope::Protocol{});
  const LoopDiagram w = DescribeLoop(b.problem);
  EXPECT_TRUE(w.Has("waves"));
  EXPECT_FALSE(w.Has("suction"));
}

TEST(Dot, DeterministicAndEveryBlockAndSignalAppears) {
  const sim::Problem p = PeriscopeProblem(periscope::Scheme::kSmcFeedforward);
  const LoopDiagram d = DescribeLoop(p);
  const std::string a = ToDot(d, "Figure 34");
  EXPECT_EQ(a, ToDot(DescribeLoop(p), "Figure 34"));
  EXPECT_EQ(a, ToDot(DescribeLoop(PeriscopeProblem(periscope::Scheme::kSmcFeedforward)), "Figure 34"));
  for (const Block& b : d.blocks) EXPECT_NE(a.find("  " + b.id + " ["), std::string::npos) << b.id;
  for (const Signal& s : d.signals) {
    const std::string edge = s.feedback ? "  " + s.to + " -> " + s.from + " [xlabel=<" + s.label + ">, dir=back"
                                        : "  " + s.from + " -> " + s.to + " [xlabel=<" + s.label + ">";
    EXPECT_NE(a.find(edge), std::string::npos) << edge;
  }
  EXPECT_NE(a.find("rankdir=LR"), std::string::npos);
}

TEST(Render, PngAndSvgOffScreenWithoutADisplay) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  const std::string dot = ToDot(DescribeLoop(SternProblem(true, sim::FeedforwardKind::kNone)), "Test");
  const RenderedImage png = RenderDot(dot, ImageFormat::kPng);
  ASSERT_TRUE(png.ok) << png.message;
  ASSERT_GT(png.bytes.size(), 1000u);
  EXPECT_EQ(png.bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const RenderedImage svg = RenderDot(dot, ImageFormat::kSvg);
  ASSERT_TRUE(svg.ok) << svg.message;
  EXPECT_NE(svg.bytes.find("<svg"), std::string::npos);
  EXPECT_NE(svg.bytes.find("Integral state"), std::string::npos);
}

TEST(Render, ABadSourceIsAMessageNotACrash) {
  const RenderedImage r = RenderDot("digraph { a -> ", ImageFormat::kSvg);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("does not parse"), std::string::npos);
}

}  // namespace
}  // namespace smc::diagram
