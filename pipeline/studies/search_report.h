#pragma once
// Report forms of the search protocol (docs/periscope_depth.md): the evaluation trace of every
// search as CSV
// (evaluations.csv of Tables 15-17) and the protocol in words and JSON.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/periscope/optimise_design.h"

namespace smc::studies {

// Header of the trace CSV for a scheme's variables.
std::string TraceCsvHeader(const std::vector<std::string>& variable_names);

// One line per evaluation of `od` (status quoted; NaN as an empty cell).
std::string TraceCsvRows(const std::string& case_name, int replicate, const periscope::OptimisedDesign& od,
                         const std::string& optimiser);

// "NLopt COBYLA (in place of MATLAB CONSTR)" or the SLSQP sentence, and the sea protocol.
std::string OptimiserWords(const periscope::OptimisationSetup& setup);

nlohmann::json SearchProtocolJson(const periscope::OptimisedDesign& od, const periscope::OptimisationSetup& setup);

}  // namespace smc::studies
