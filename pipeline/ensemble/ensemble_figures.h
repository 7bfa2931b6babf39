#pragma once
// The figures of an ensemble report (runner/ensemble_job.h), as render::FigureSpec plus the
// plotted numbers as CSV:
//   ecdf         empirical CDF of the RMS depth error about the command, one panel per
//                case, one curve per design (a diverged member has no RMS: its curve
//                ends below 1 by the diverged share);
//   probability  P(settled), P(within), P(not diverged) per case (x) and design: the
//                Wilson 95 % interval as a vertical bar, the estimate as a short tick;
//   convergence  the running mean RMS (and its 95 % interval, the thin outer lines of the
//                same colour) against the member count, one panel per case.
#include <string>
#include <vector>

#include "pipeline/ensemble/aggregate.h"
#include "pipeline/render/figure.h"

namespace smc::ensemble {

struct EnsembleFigure {
  std::string stem;  // file stem: <name>_ecdf, ...
  render::FigureSpec spec;
  std::string csv;
};

std::vector<EnsembleFigure> EnsembleFigures(const std::string& name, const EnsemblePlan& plan,
                                            const std::vector<CaseAggregate>& aggregates);

}  // namespace smc::ensemble
