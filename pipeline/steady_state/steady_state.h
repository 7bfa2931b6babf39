#pragma once
// Steady states of the stern-plane sliding mode law under a constant disturbance
// and its critical switching gain (Eq. 150-184, Tables 13-14), in three modes:
//
//  kAsPrinted   the thesis's own formulas: theta from Eq. 174 (independent of the law),
//               w = u tan(theta) (Eq. 175), delta from Eq. 177 as printed (F_d without
//               the cos(theta) of Eq. 169), sigma and z from the law (Eq. 178),
//               eta_crit from Eq. 179; below eta_crit the saturated law (Eq. 180),
//               w = u tan(theta) + z' (Eq. 183) and the thesis's choice of sign(sigma).
//  kConsistent  the full nonlinear equilibrium of Eq. 169-173 under the law (Ceres),
//               below eta_crit with the sign of sigma that the drift itself produces
//               (sigma -> +inf when S_z z' > 0).
//  kLinear      the linear analysis of Eq. 153-168 (closed-form linear solves); also
//               the starting guesses of the nonlinear roots.
//
// At every steady state q = 0. With eta >= eta_crit depth settles (z' = 0) at a z that
// depends on eta; below it the switching term saturates and depth drifts at z'_ss.
// The integral law (Eq. 194-199) is handled too: z = z_cmd at steady state and zI
// takes the part of sigma that z carries in the basic law.
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/control/control_law.h"

namespace smc::steady {

enum class Mode { kAsPrinted, kConsistent, kLinear };
std::string ToString(Mode mode);

struct Request {
  SuboffModel model;
  ControlLaw law;         // one control on the stern planes; 4 states, or 5 with zI
  double F_d = 0.0;       // ft/s^2
  double M_d = 0.0;       // rad/s^2
  std::vector<double> eta_over_eta_crit;
  int as_printed_sign_sigma = -1;  // the thesis's sign(sigma) on the saturated branch
};

// How a steady state or a critical gain was found, or why not (the status shape of
// docs/conventions.md: a code, a message, ok()).
enum class SolveStatus {
  kSolved,              // a root of the equations (or a closed form)
  kNotConverged,        // Ceres failed or left a residual above 1e-11
  kOffBranch,           // the root lies off the branch it was solved on (|sigma / phi| > 1)
  kNoConsistentSign,    // no saturated branch whose sign(sigma) the drift itself produces
  kCriticalGainFailed,  // the row's eta is a multiple of an eta_crit that was not solved
};
const char* ToString(SolveStatus status);  // solved | not_converged | off_branch | ...

struct Row {
  Mode mode = Mode::kConsistent;
  double eta_over_eta_crit = 0.0;
  double eta = 0.0;
  SolveStatus status = SolveStatus::kNotConverged;
  std::string message;      // the solve in words (Ceres termination, branch checks)
  bool ok() const { return status == SolveStatus::kSolved; }
  bool drifting = false;    // z -> +-inf at z'_ss
  double w_ft_s = 0.0, q_rad_s = 0.0, theta_rad = 0.0;
  double z_ft = 0.0;        // +-inf when drifting
  double zI_ft_s = 0.0;     // integral law only (+-inf when z settles off command... see status)
  double delta_rad = 0.0;
  double zdot_ft_s = 0.0;
  double sigma = 0.0;       // +-inf when drifting
  int sign_sigma = 0;       // saturated branch only
  int iterations = 0;
  double max_equation_residual = 0.0;  // of the full nonlinear equations (consistent mode)
};

struct EtaCrit {
  double value = 0.0;
  SolveStatus status = SolveStatus::kNotConverged;
  std::string message;  // the solve in words
  bool ok() const { return status == SolveStatus::kSolved; }
};

struct Result {
  EtaCrit eta_crit_as_printed, eta_crit_consistent, eta_crit_linear;
  std::vector<Row> rows;  // for each ratio: as printed, consistent, linear
};

// Critical gain of one mode (Eq. 163, 179).
EtaCrit CriticalGain(const Request& request, Mode mode);

// One steady state at switching gain eta (eta = 0: the linear part of the law alone).
Row SolveSteadyState(const Request& request, Mode mode, double eta);

// Every row of the request, in every mode.
Result SolveAll(const Request& request);

}  // namespace smc::steady
