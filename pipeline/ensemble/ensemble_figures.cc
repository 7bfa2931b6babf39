// Figures of kind ensemble (ensemble_figures.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/compare/cells.h"
#include "pipeline/ensemble/ensemble_figures.h"

namespace smc::ensemble {
namespace {
namespace figure_forms {  // (a unity batch shares one anonymous namespace)

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A number of the plotted data: the table-cell spelling of table.csv in the same report
// (compare::FormatNumber); NaN is a number that does not exist (the interval of one member,
// the probability of no member): "n/a".
std::string CsvNum(double v, int decimals) { return compare::FormatNumber(v, decimals, "n/a"); }

void Grid(std::size_t panels, int* rows, int* cols) {
  *cols = panels <= 3 ? static_cast<int>(panels) : 2;
  *rows = static_cast<int>((panels + static_cast<std::size_t>(*cols) - 1) / static_cast<std::size_t>(*cols));
}

// Pads the panel list to rows x cols with empty panels (no series, fixed unit axes).
void Pad(render::FigureSpec& f) {
  while (static_cast<int>(f.panels.size()) < f.rows * f.cols) {
    render::Panel p;
    p.x.min = 0, p.x.max = 1, p.y.min = 0, p.y.max = 1;
    f.panels.push_back(p);
  }
}

// A figure of one panel per case on a grid (the ECDF and convergence figures): its stem,
// title, grid and CSV header.
EnsembleFigure CaseGridFigure(const std::string& stem, const std::string& title,
                              const std::string& csv_header, std::size_t cases) {
  EnsembleFigure f;
  f.stem = stem;
  f.spec.title = title;
  Grid(cases, &f.spec.rows, &f.spec.cols);
  f.csv = csv_header;
  return f;
}

// The panel of one case, titled by its label.
render::Panel CasePanel(const std::string& case_label, const std::string& x_title,
                        const std::string& y_title) {
  render::Panel p;
  p.title = case_label;
  p.x.title = x_title;
  p.y.title = y_title;
  return p;
}

EnsembleFigure Ecdf(const std::string& name, const EnsemblePlan& plan,
                    const std::vector<CaseAggregate>& agg) {
  EnsembleFigure f = CaseGridFigure(name + "_ecdf",
                                    name + ": empirical CDF of the RMS depth error about the command",
                                    "case,design,rms_about_command_ft,ecdf\n", plan.cases.size());
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    render::Panel p = CasePanel(plan.cases[c].label, "RMS about command (ft)", "fraction of members");
    p.y.min = 0.0, p.y.max = 1.0;
    for (std::size_t d = 0; d < plan.designs.size(); ++d) {
      std::vector<double> v;
      for (double x : agg[c].designs[d].rms_values)
        if (std::isfinite(x)) v.push_back(x);
      std::sort(v.begin(), v.end());
      render::Series s;
      s.label = plan.designs[d].label;
      const double n = double(agg[c].designs[d].rms_values.size());
      for (std::size_t k = 0; k < v.size(); ++k) {  // steps: (x_k, k/n) -> (x_k, (k+1)/n)
        s.x.push_back(v[k]), s.y.push_back(double(k) / n);
        s.x.push_back(v[k]), s.y.push_back(double(k + 1) / n);
        f.csv += "\"" + plan.cases[c].label + "\"," + plan.designs[d].label + "," +
                 CsvNum(v[k], 6) + "," + CsvNum(double(k + 1) / n, 6) + "\n";
      }
      p.series.push_back(std::move(s));
    }
    f.spec.panels.push_back(std::move(p));
  }
  Pad(f.spec);
  return f;
}

EnsembleFigure Probabilities(const std::string& name, const EnsemblePlan& plan,
                             const std::vector<CaseAggregate>& agg) {
  EnsembleFigure f;
  f.stem = name + "_probabilities";
  f.spec.title = name + ": probabilities with Wilson 95 % intervals";
  // One panel per quantity, one under the other, each case named under its group of designs.
  f.spec.rows = 3, f.spec.cols = 1;
  f.spec.height = 1500;
  std::vector<std::pair<double, std::string>> cases;
  for (std::size_t c = 0; c < plan.cases.size(); ++c) cases.emplace_back(double(c + 1), plan.cases[c].label);
  f.csv = "quantity,case,design,k,n,estimate,low95,high95\n";
  const std::size_t nd = plan.designs.size();
  for (const char* q : {"settled", "within", "not diverged"}) {
    render::Panel p;
    p.title = std::string("P(") + q + ")";
    p.x.title = "case";
    p.y.title = "probability";
    // The cases clear of the frame, and room on the right for the legend of the first panel.
    p.x.min = 0.0, p.x.max = double(plan.cases.size()) + 1.6;
    p.x.categories = cases;
    p.legend = std::string(q) == "settled";  // one legend for the three panels (same designs)
    p.y.min = 0.0, p.y.max = 1.0;
    for (std::size_t d = 0; d < nd; ++d) {
      render::Series s;
      s.label = plan.designs[d].label;
      for (std::size_t c = 0; c < plan.cases.size(); ++c) {
        const auto& a = agg[c].designs[d];
        Proportion pr = std::string(q) == "settled" ? a.settled
                                  : std::string(q) == "within" ? a.within
                                                               : a.diverged;
        if (std::string(q) == "not diverged")
          pr = {pr.n - pr.k, pr.n, 1.0 - pr.estimate, {1.0 - pr.ci.high, 1.0 - pr.ci.low}};
        const double x = double(c + 1) + 0.6 * ((double(d) + 0.5) / double(nd) - 0.5);
        for (double px : {x, x, kNaN, x - 0.04, x + 0.04, kNaN}) s.x.push_back(px);
        for (double py : {pr.ci.low, pr.ci.high, kNaN, pr.estimate, pr.estimate, kNaN}) s.y.push_back(py);
        f.csv += std::string(q) + ",\"" + plan.cases[c].label + "\"," + plan.designs[d].label + "," +
                 std::to_string(pr.k) + "," + std::to_string(pr.n) + "," +
                 CsvNum(pr.estimate, 6) + "," + CsvNum(pr.ci.low, 6) +
                 "," + CsvNum(pr.ci.high, 6) + "\n";
      }
      p.series.push_back(std::move(s));
    }
    f.spec.panels.push_back(std::move(p));
  }
  return f;
}

EnsembleFigure Convergence(const std::string& name, const EnsemblePlan& plan,
                           const std::vector<CaseAggregate>& agg) {
  EnsembleFigure f = CaseGridFigure(
      name + "_convergence",
      name + ": running mean RMS about the command against the member count (95 % interval)",
      "case,design,members,mean,low95,high95\n", plan.cases.size());
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    render::Panel p = CasePanel(plan.cases[c].label, "members", "mean RMS (ft)");
    p.x.min = 0.0;
    for (std::size_t d = 0; d < plan.designs.size(); ++d) {
      render::Series s;
      s.label = plan.designs[d].label;
      const auto& run = agg[c].designs[d].running_rms;
      for (int part = 0; part < 3; ++part) {  // mean, then the interval's two bounds
        for (const auto& r : run) {
          s.x.push_back(double(r.members));
          s.y.push_back(part == 0 ? r.mean : part == 1 ? r.ci.low : r.ci.high);
        }
        s.x.push_back(kNaN), s.y.push_back(kNaN);
      }
      for (const auto& r : run)
        f.csv += "\"" + plan.cases[c].label + "\"," + plan.designs[d].label + "," +
                 std::to_string(r.members) + "," + CsvNum(r.mean, 6) + "," +
                 CsvNum(r.ci.low, 6) + "," + CsvNum(r.ci.high, 6) + "\n";
      p.series.push_back(std::move(s));
    }
    f.spec.panels.push_back(std::move(p));
  }
  Pad(f.spec);
  return f;
}

}  // namespace figure_forms
}  // namespace

std::vector<EnsembleFigure> EnsembleFigures(const std::string& name, const EnsemblePlan& plan,
                                            const std::vector<CaseAggregate>& agg) {
  using namespace figure_forms;
  return {Ecdf(name, plan, agg), Probabilities(name, plan, agg), Convergence(name, plan, agg)};
}

}  // namespace smc::ensemble
