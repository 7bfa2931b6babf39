#pragma once
// A small ensemble scenario for the tests (two cases, two designs, 300-s runs), written
// into a per-test temporary folder with an absolute model path.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/scratch_dir.h"

namespace smc::test_support {

inline std::string ReducedEnsembleYaml(int members, const std::string& spread = "blanket: 0.2") {
  return std::string(R"(name: ens_test
kind: ensemble
description: test
model: )") + SMC_SOURCE_ROOT + R"(/models/suboff_6kt.yaml
ensemble:
  members: )" + std::to_string(members) + R"(
  full_size_members: 1000
  seed: 7
  simulation: {duration_s: 300, sample_dt_s: 1.0, rtol: 1.0e-6, atol: 1.0e-8}
  initial_state: {w: 0.0, q: 0.0, theta_deg: 0.0, z: 0.0, x_e: 0.0}
  metrics: {window_from_s: 0, within_band_ft: 1.0, within_required_fraction: 0.9,
            settle_window_s: 50, settle_band_ft: 0.05, divergence_ft: 1000}
  cases:
    - label: spread
      disturbance: {F_d: 0.0, M_d: 0.001}
      spread: {distribution: normal, )" + spread + R"(, trim: 0.1}
    - label: nominal
      disturbance: {F_d: 0.0, M_d: 0.001}
      spread: {distribution: uniform}
  designs:
    - label: basic
      eta_over_eta_crit: 2
      controller:
        family: sliding_mode
        variant: basic
        planes: [stern]
        law: {source: printed, S_T: [[1.0, -67.5592, -15.4082, 0.0830]], K: [[-0.2803, 84.8578, 7.06, 0.0]]}
        phi: [1.0]
    - label: LQR
      controller:
        family: state_feedback
        variant: basic
        planes: [stern]
        law: {source: lqr, Q_diag: [100, 100, 100, 1], R_diag: [1]}
)";
}

// A small periscope-depth ensemble (pipeline/ensemble/periscope_members.h): ss3_head with the
// calibrated scales of Tables 15-18, each member in its own sea, 60-s runs, a nominal and a
// 20 % case, two designs that need no optimisation (Table 15's printed optimum, Table 18's
// initial full-state LQR): a member costs milliseconds, the calibration about a second.
inline std::string ReducedPeriscopeYaml(int members) {
  const std::string root = SMC_SOURCE_ROOT;
  return "name: ens_periscope_test\nkind: ensemble\ndescription: test\nmodel: " + root +
         "/models/suboff_6kt.yaml\n"
         "ensemble:\n  members: " + std::to_string(members) + "\n  full_size_members: 1000\n  seed: 11\n"
         "  periscope:\n    summary_from: " + root + "/scenarios/table18.yaml\n    case: ss3_head\n"
         "    protocol: {z_cmd_ft: 55.0, start: trimmed, settle_s: 20, t_end_s: 60, sample_dt_s: 0.5,\n"
         "               rtol: 1.0e-6, max_step_s: 0.5}\n"
         "  metrics: {window_from_s: 20, within_band_ft: 1.0, within_required_fraction: 0.95,\n"
         "            broach_depth_ft: 45, settle_window_s: 20, settle_band_ft: 0.05, divergence_ft: 1000}\n"
         "  cases:\n"
         "    - {label: nominal, spread: {distribution: normal, blanket: 0.0}}\n"
         "    - {label: spread, spread: {distribution: normal, blanket: 0.2}}\n"
         "  designs:\n"
         "    - {label: T15 printed, mimo: {table: 15, design: printed_optimised}}\n"
         "    - {label: full_state, mimo: {table: 18, scheme: full_state, design: initial}}\n";
}

// TempPath(name) (scratch_dir.h), emptied.
inline std::filesystem::path TempDir(const std::string& name) {
  const auto dir = TempPath(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string WriteFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace smc::test_support
