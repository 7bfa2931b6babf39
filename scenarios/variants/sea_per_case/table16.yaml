name: table16
kind: optimisation
description: >-
  VARIANT (not part of make reproduce; calibration modes, docs/periscope_depth.md): the sea of the shipped reports before issue 20: per_case calibration, baseline structure (docs/sea_study.md). Table 18 cites its claim count beside the default sea's.
  Table 16: MIMO sliding mode with disturbance feedforward inside the sliding surfaces
  (Eq. 222-227) optimised in each sea case (Eq. 228-229): design variables the theta and z rows
  of S, eta1, eta2, H, F and the filter cut-off w_co; objective the RMS of depth about the
  commanded depth; constraint real(eig(A22 - A21 S2^T)) < E. Sea and calibration as Table 15.
model: ../../../models/suboff_6kt.yaml
reference: ../../../reference/thesis_tables.yaml
table: 16
scheme: smc_feedforward
sea_from: table15.yaml       # waves and calibration (the same calibrated sea for every table)
optimisation:
  objective: rms_about_command
  max_real_eigenvalue: -0.01 # E
  search_protocol:
    z_cmd_ft: 55.0
    start: trimmed
    settle_s: 100.0
    t_end_s: 400.0
    sample_dt_s: 0.5
    rtol: 1.0e-4
    max_step_s: 1.0
  reporting_protocol:        # as the calibration protocol of table15.yaml
    z_cmd_ft: 55.0
    start: trimmed
    settle_s: 100.0
    t_end_s: 400.0
    sample_dt_s: 0.5
    rtol: 1.0e-6
    max_step_s: 1.0
  max_evaluations: 250          # 120 ended every case at NLOPT_MAXEVAL_REACHED (9 variables)
  xtol_rel_scaled: 1.0e-3
  initial_step_scaled: 1.0
  threads: 2
# Realisation spread (realisation_spread.h): the initial, the optimised and the printed
# optimised designs again in 16 realisations of each case's sea, seeds s, s + 1000, ...
# (member 0 = the case's own realisation), to show how much one 300-s realisation decides.
realisation_spread:
  realisations: 16
  seed_stride: 1000
# The printed initial values of Table 16, copied from the thesis table (K follows from S).
initial_designs:
  ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], w_co_rad_s: 0.25}
  ss3_beam: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], w_co_rad_s: 0.25}
  ss4_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], w_co_rad_s: 0.25}
  ss4_beam: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], w_co_rad_s: 0.25}
# The printed OPTIMISED designs of Table 16, copied from the thesis table: they are evaluated
# in the rebuilt sea beside the pipeline's own optimum (docs/rebuilt.md).
printed_optimised_designs:
  ss3_head: {S_lower: [[-0.0981, 1.7281], [0.0166, -0.096]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], w_co_rad_s: 0.25}
  ss3_beam: {S_lower: [[-0.1255, 2.1291], [0.0400, -0.0473]], eta: [0.0542, 0.0578], phi: [1, 1], H_F_klb: [20.2, 0.1], w_co_rad_s: 0.350}
  ss4_head: {S_lower: [[-1.9567, 3.8086], [-0.0445, -0.1476]], eta: [0.1853, 0.0544], phi: [1, 1], H_F_klb: [20.7, 1.3], w_co_rad_s: 0.267}
  ss4_beam: {S_lower: [[-0.1167, 1.8775], [-0.0155, -0.0240]], eta: [0.0596, 0.0548], phi: [1, 1], H_F_klb: [20.1, 0.0], w_co_rad_s: 0.245}
