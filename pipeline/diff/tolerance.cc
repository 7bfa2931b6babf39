#include "pipeline/diff/tolerance.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace smc::diff {

const std::vector<Tolerance>& ToleranceClasses() {
  static const std::vector<Tolerance> classes = {
      {"closed_form", 1e-9, 1e-12,
       "arithmetic on printed numbers and the model (Utkin, SLICOT Riccati, eigenvalues, the audit): "
       "a different BLAS or libm changes only the last bits"},
      {"converged_solver", 1e-7, 1e-10,
       "roots converged by Ceres to a tight tolerance (steady states, eta_crit)"},
      {"integration", 1e-5, 1e-7,
       "Dormand-Prince runs at rtol 1e-6, atol 1e-8: ten times the error control, which a flipped "
       "step acceptance can move"},
      {"step_counts", 0.02, 5.0,
       "accepted steps and right-hand-side evaluations of an adaptive run: a flipped step "
       "acceptance adds or removes a few"},
      {"optimiser_path", 1e-3, 1e-6,
       "numbers at the end of an optimiser's path (calibrated wave scales, COBYLA optima, what is "
       "evaluated at them, the spreads over realisations and the claims built on them)"},
  };
  return classes;
}

const Tolerance& ToleranceNamed(const std::string& name) {
  for (const auto& t : ToleranceClasses())
    if (t.name == name) return t;
  std::fprintf(stderr, "bug: no tolerance class named '%s'\n", name.c_str());
  std::abort();
}

namespace {

// The class of each scenario kind's numbers (see tolerance.h).
std::string KindClass(const std::string& kind) {
  if (kind == "control_laws" || kind == "gain_audit") return "closed_form";
  if (kind == "steady_state") return "converged_solver";
  // An ensemble runs the stern-plane laws on drawn plants with the same integrator settings.
  if (kind == "simulation" || kind == "ensemble") return "integration";
  if (kind == "optimisation" || kind == "approach" || kind == "comparison_summary") return "optimiser_path";
  // index.md repeats every report's summary line; each number is held to its own class in
  // its own report, so the index uses the loosest.
  if (kind == "index") return "optimiser_path";
  return "closed_form";
}

}  // namespace

const Tolerance& ToleranceFor(const std::string& kind, const std::string& key) {
  // A printed number copied from the reference file is not computed at all.
  std::string lower = key.substr(0, 9);
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "published") return ToleranceNamed("closed_form");
  const std::string cls = KindClass(kind);
  // Step counts of an adaptive integrator, wherever the integration itself is not already
  // held to a looser class.
  if ((key == "steps" || key == "rhs_evaluations") && cls != "optimiser_path") return ToleranceNamed("step_counts");
  return ToleranceNamed(cls);
}

bool Within(double a, double b, const Tolerance& tolerance, double printed_unit) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  const double allowed = tolerance.absolute + tolerance.relative * std::max(std::abs(a), std::abs(b)) + printed_unit;
  return std::abs(a - b) <= allowed;
}

}  // namespace smc::diff
