// The probability figure of an ensemble report (pipeline/ensemble/ensemble_figures.h): one
// legend for its three panels, and every case's bars clear of the panel frame.
#include "pipeline/ensemble/ensemble_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace smc::ensemble {
namespace {

ensemble::EnsemblePlan PlanOf(std::size_t cases, std::size_t designs) {
  ensemble::EnsemblePlan plan;
  for (std::size_t c = 0; c < cases; ++c) {
    ensemble::PlantCase pc;
    pc.label = "case " + std::to_string(c + 1);
    plan.cases.push_back(pc);
  }
  for (std::size_t d = 0; d < designs; ++d) {
    ensemble::DesignSpec ds;
    ds.label = "design " + std::to_string(d + 1);
    plan.designs.push_back(ds);
  }
  return plan;
}

std::vector<ensemble::CaseAggregate> AggregatesOf(std::size_t cases, std::size_t designs) {
  std::vector<ensemble::CaseAggregate> agg(cases);
  for (auto& c : agg)
    for (std::size_t d = 0; d < designs; ++d) {
      ensemble::DesignAggregate a;
      a.members = 10;
      a.settled = ensemble::Wilson(10, 10);  // estimates at 1: where a legend would sit
      a.within = ensemble::Wilson(9, 10);
      a.diverged = ensemble::Wilson(0, 10);
      c.designs.push_back(a);
    }
  return agg;
}

const EnsembleFigure& Named(const std::vector<EnsembleFigure>& figures, const std::string& stem) {
  for (const EnsembleFigure& f : figures)
    if (f.stem == stem) return f;
  ADD_FAILURE() << "no figure " << stem;
  return figures.front();
}

TEST(EnsembleFigures, ProbabilitiesHaveOneLegendAndBarsInsideTheFrame) {
  const std::size_t cases = 3, designs = 9;
  const auto figures = EnsembleFigures("x", PlanOf(cases, designs), AggregatesOf(cases, designs));
  const EnsembleFigure& f = Named(figures, "x_probabilities");
  ASSERT_EQ(f.spec.panels.size(), 3u);
  EXPECT_TRUE(f.spec.panels[0].legend);
  EXPECT_FALSE(f.spec.panels[1].legend);
  EXPECT_FALSE(f.spec.panels[2].legend);
  EXPECT_EQ(f.spec.rows, 3);  // one panel under the other: room for the cases' names
  const ensemble::EnsemblePlan plan = PlanOf(cases, designs);
  for (const render::Panel& p : f.spec.panels) {
    ASSERT_TRUE(p.x.min && p.x.max);
    // Each case is named under its group of designs, at x = 1 .. cases (not "case 1 .. n").
    ASSERT_EQ(p.x.categories.size(), cases);
    for (std::size_t c = 0; c < cases; ++c) {
      EXPECT_EQ(p.x.categories[c].first, double(c + 1));
      EXPECT_EQ(p.x.categories[c].second, plan.cases[c].label);
    }
    ASSERT_EQ(p.series.size(), designs);
    for (const render::Series& s : p.series)
      for (double x : s.x) {
        if (!std::isfinite(x)) continue;
        EXPECT_GT(x, *p.x.min + 0.25) << p.title << " " << s.label;
        EXPECT_LT(x, *p.x.max - 0.25) << p.title << " " << s.label;
      }
  }
}

TEST(EnsembleFigures, DataSpellsAMissingNumberAsTheTableCsvDoes) {
  // The interval of one member and the probability of no member do not exist: "n/a", as in
  // table.csv (compare::FormatNumber), never an empty cell.
  auto agg = AggregatesOf(1, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  agg[0].designs[0].running_rms = {{1, 12.5, {nan, nan}}, {2, 13.0, {-inf, inf}}};
  agg[0].designs[0].settled = ensemble::Wilson(0, 0);
  const auto figures = EnsembleFigures("x", PlanOf(1, 1), agg);
  const std::string& convergence = Named(figures, "x_convergence").csv;
  EXPECT_NE(convergence.find("\"case 1\",design 1,1,12.500000,n/a,n/a\n"), std::string::npos) << convergence;
  EXPECT_NE(convergence.find("\"case 1\",design 1,2,13.000000,-inf,inf\n"), std::string::npos) << convergence;
  const std::string& probabilities = Named(figures, "x_probabilities").csv;
  EXPECT_NE(probabilities.find(",\"case 1\",design 1,0,0,n/a,0.000000,1.000000\n"), std::string::npos)
      << probabilities;
}

}  // namespace
}  // namespace smc::ensemble
