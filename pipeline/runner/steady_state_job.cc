// Tables 13-14: steady states and the critical gain, as printed / consistent / linear. The
// solves, the rounding study and the comparison are the steady-state stage's
// (pipeline/steady_state/comparison.h); its forms are steady_report.h. This job reads the
// scenario, calls them and stores what they return.
#include "pipeline/compare/cells.h"
#include "pipeline/runner/job.h"
#include "pipeline/steady_state/comparison.h"
#include "pipeline/steady_state/rounding.h"
#include "pipeline/steady_state/steady_report.h"

namespace smc::runner {
namespace {

using compare::FormatNumber;

// The rounding intervals' moved solves (about 60 steady-state and critical-gain solves for
// Table 13, most of the report's computation) run on both cores of the target machine.
constexpr int kRoundingThreads = 2;

// The interval each as-printed cell spans under the rounding of the printed coefficients
// (pipeline/steady_state/rounding.h, docs/steady_states.md).
steady::RoundingResult AsPrintedRounding(const scenario::Scenario& s, const steady::Request& rq) {
  const steady::PrintedText text = steady::ReadPrintedText(s.model_file, s.file, s.source_text.get());
  return steady::RoundingIntervals(rq, steady::Mode::kAsPrinted,
                                   steady::RoundedCoefficients(text, rq.law.planes.at(0)),
                                   kRoundingThreads);
}

JobOutput LawNotBuilt(const scenario::Scenario& s, const design::BuiltLaw& built) {
  JobOutput out;
  out.solver_failures = true;
  out.result["steady_state"] = {{"status", "law not built: " + built.message}};
  out.summary = "law not built: " + built.message;
  out.title = s.name + ": control law not built";
  out.markdown = "The control law could not be built: " + built.message + "\n";
  return out;
}

steady::PublishedTable PublishedOf(const scenario::Scenario& s) {
  if (!s.compare) return {};
  return {&s.reference(), s.compare->table, s.compare->tolerance};  // parsed once, at load
}

}  // namespace

JobOutput RunSteadyState(const scenario::Scenario& s, const scenario::SteadyStateSpec& spec) {
  design::LawRequest lr = spec.controller.law;
  lr.eta.assign(lr.planes.size(), 1.0);
  const design::BuiltLaw built = design::BuildLaw(s.model, lr);
  if (!built.ok) return LawNotBuilt(s, built);
  JobOutput out;
  const steady::Request rq{s.model, built.law, spec.disturbance.F_d_ft_s2,
                           spec.disturbance.M_d_rad_s2, spec.eta_over_eta_crit,
                           spec.as_printed_sign_sigma};
  const steady::Result res = steady::SolveAll(rq);
  const steady::RoundingResult rounding = AsPrintedRounding(s, rq);
  const steady::PublishedTable published = PublishedOf(s);
  const steady::Comparison cmp = steady::Compare(rq, res, rounding, published);
  out.cells_compared = cmp.compared;
  out.cells_exceeding = cmp.exceeding;
  for (const steady::Row& r : res.rows) out.solver_failures |= !r.ok();
  nlohmann::json ss = steady::SteadyJson(built.law, rq, res);
  ss["comparison"] = steady::ComparisonJson(cmp, rounding);
  ss["rounding"] = {{"mode", "as_printed"}, {"ok", rounding.ok}, {"status", rounding.status},
                    {"coefficients_moved", rounding.coefficients}};
  out.result["steady_state"] = ss;
  const auto& d = spec.disturbance;
  out.title = s.name + ": steady states under F_d = " + FormatNumber(d.F_d_ft_s2, 3) +
              " ft/s^2, M_d = " + FormatNumber(d.M_d_rad_s2, 4) + " rad/s^2";
  out.markdown = steady::SteadyMarkdown(cmp, rounding, published.Tolerance("w_ss"), built.law,
                                        spec.as_printed_sign_sigma);
  out.files.Add("table.csv", steady::CellsCsv(cmp, rounding));
  out.summary = std::to_string(out.cells_compared) + " published cells, " +
                std::to_string(out.cells_exceeding) + " outside tolerance; eta_crit as printed " +
                FormatNumber(res.eta_crit_as_printed.value, 4) + " (published " +
                (published.ref ? cmp.eta_crit.published.text : std::string("-")) + ")";
  return out;
}

}  // namespace smc::runner
