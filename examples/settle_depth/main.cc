// Uses the installed SmcDepthControl package (find_package; smc::design,
// smc::steady_state, smc::simulate, smc::models): designs the stern-plane sliding
// mode law by Utkin's method (Eq. 130-146), finds its critical switching gain and the
// steady state under a constant pitch moment (Eq. 150-179, consistent mode), then
// simulates the nonlinear closed loop (Eq. 169-173) at twice the critical gain and
// checks that the run settles at that steady state.
//
//   settle_depth MODEL.yaml     (the installed ${SmcDepthControl_DATA_DIR}/models/suboff_6kt.yaml)
// Exit status 0 when the run settles at the steady state, 1 when not, 2 on bad input.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "models/model_loader.h"
#include "pipeline/design/law_builder.h"
#include "pipeline/simulate/metrics.h"
#include "pipeline/simulate/simulate.h"
#include "pipeline/steady_state/steady_state.h"

namespace {

constexpr double kMomentDisturbance_rad_s2 = 0.001;  // M_d of Table 13
constexpr double kEtaOverEtaCrit = 2.0;

smc::design::BuiltLaw SternLaw(const smc::SuboffModel& model) {
  smc::design::LawRequest request;
  request.planes = {smc::kStern};
  request.spec.source = smc::design::LawSource::kUtkinLqr;
  request.spec.Q_diag = {100, 100, 100, 1};  // the weights behind Eq. 186-187
  request.phi = {1.0};
  request.eta = {1.0};
  return smc::design::BuildLaw(model, request);
}

int Run(const std::string& model_path) {
  const smc::SuboffModel model = smc::LoadModel(model_path);
  smc::design::BuiltLaw built = SternLaw(model);
  if (!built.ok) {
    std::printf("design failed: %s\n", built.message.c_str());
    return 1;
  }

  const smc::steady::Request request{model, built.law, 0.0, kMomentDisturbance_rad_s2, {}, -1};
  const smc::steady::EtaCrit eta_crit =
      smc::steady::CriticalGain(request, smc::steady::Mode::kConsistent);
  if (!eta_crit.ok()) {
    std::printf("critical gain failed: %s\n", eta_crit.message.c_str());
    return 1;
  }
  const double eta = kEtaOverEtaCrit * eta_crit.value;
  const smc::steady::Row steady =
      smc::steady::SolveSteadyState(request, smc::steady::Mode::kConsistent, eta);
  if (!steady.ok()) {
    std::printf("steady state failed: %s\n", steady.message.c_str());
    return 1;
  }

  smc::sim::Problem problem;
  problem.model = model;
  problem.law = built.law;
  problem.law.eta(0) = eta;
  problem.disturbance =
      std::make_shared<smc::sim::ConstantDisturbance>(0.0, kMomentDisturbance_rad_s2);
  smc::sim::IntegratorOptions options;
  options.t_end_s = 1500.0;
  const smc::sim::SimulationResult run = smc::sim::Simulate(problem, options);
  smc::sim::SteadyTarget target;
  target.z_ft = steady.z_ft;
  target.theta_rad = steady.theta_rad;
  target.delta_stern_rad = steady.delta_rad;
  const smc::sim::SettleResult settle = smc::sim::FindSettling(run.samples, target);

  std::printf("eta_crit (consistent)     %.6g\n", eta_crit.value);
  std::printf("steady state at eta = %.6g: z = %.6g ft, theta = %.6g rad, delta_s = %.6g rad\n",
              eta, steady.z_ft, steady.theta_rad, steady.delta_rad);
  std::printf("simulation: %s\n", run.BriefReport().c_str());
  std::printf("final z = %.6g ft; settled at the steady state: %s (worst: %s, ratio %.3g)\n",
              run.final_state[smc::kZ], settle.settled ? "yes" : "no",
              settle.worst_quantity.c_str(), settle.worst_ratio);
  return run.ok() && settle.settled ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: settle_depth MODEL.yaml\n");
    return 2;
  }
  try {
    return Run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "settle_depth: %s\n", e.what());
    return 2;
  }
}
