// Report forms of the search protocol (search_report.h).
#include "pipeline/studies/search_report.h"

#include <cmath>
#include <sstream>

#include "pipeline/studies/spread_report.h"

namespace smc::studies {

// Header of the trace CSV for a scheme's variables.
std::string TraceCsvHeader(const std::vector<std::string>& variable_names) {
  std::string h = "case,replicate,sea_per_evaluation,optimiser,index,seed";
  for (const auto& n : variable_names) h += "," + n;
  return h + ",rms_error_ft,mean_depth_ft,feasible,status,best_seen\n";
}

// One line per evaluation of `od` (status quoted; NaN as an empty cell).
std::string TraceCsvRows(const std::string& case_name, int replicate,
                                const periscope::OptimisedDesign& od, const std::string& optimiser) {
  std::ostringstream o;
  o.precision(10);
  auto num = [&](double v) {
    if (std::isfinite(v)) o << v;
  };
  for (const periscope::TraceEntry& t : od.trace) {
    o << case_name << ',' << replicate << ',' << periscope::ToString(od.sea_per_evaluation) << ','
      << optimiser << ',' << t.index << ',' << t.seed;
    for (double x : t.x) {
      o << ',';
      num(x);
    }
    o << ',';
    num(t.rms_error_ft);
    o << ',';
    num(t.mean_depth_ft);
    std::string status = t.status;
    for (char& c : status)
      if (c == '"' || c == '\n') c = '\'';
    o << ',' << (t.feasible ? 1 : 0) << ",\"" << status << "\"," << (t.index == od.best_seen ? 1 : 0)
      << '\n';
  }
  return o.str();
}

// "NLopt COBYLA (in place of MATLAB CONSTR)" or the SLSQP sentence, and the sea protocol.
std::string OptimiserWords(const periscope::OptimisationSetup& setup) {
  std::ostringstream o;
  if (setup.options.algorithm == opt::Algorithm::kSlsqp)
    o << "NLopt SLSQP (sequential quadratic programming, as MATLAB CONSTR) with forward-difference "
         "gradients (step "
      << setup.options.fd_step_scaled << " in scaled variables)";
  else
    o << "NLopt COBYLA (in place of MATLAB CONSTR)";
  if (setup.sea_per_evaluation == periscope::SeaPerEvaluation::kRedraw)
    o << ", each evaluation in a fresh realisation of the case's sea (sea_per_evaluation: redraw; "
         "the first, the initial design, in the case's own)";
  return o.str();
}

nlohmann::json SearchProtocolJson(const periscope::OptimisedDesign& od,
                                         const periscope::OptimisationSetup& setup) {
  nlohmann::json j = {{"sea_per_evaluation", periscope::ToString(setup.sea_per_evaluation)},
                      {"optimiser", opt::ToString(setup.options.algorithm)},
                      {"evaluations", od.trace.size()},
                      {"best_seen_index", od.best_seen}};
  if (setup.options.algorithm == opt::Algorithm::kSlsqp)
    j["fd_step_scaled"] = setup.options.fd_step_scaled;
  if (!od.trace.empty()) {
    j["first_evaluation_rms_ft"] = JsonNumber(od.trace.front().rms_error_ft);
    j["first_evaluation_seed"] = od.trace.front().seed;
  }
  if (od.best_seen >= 0) {
    j["best_seen_rms_ft"] = JsonNumber(od.trace[od.best_seen].rms_error_ft);
    j["best_seen_seed"] = od.trace[od.best_seen].seed;
  }
  return j;
}

}  // namespace smc::studies
