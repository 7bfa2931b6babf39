name: table15
kind: optimisation
description: >-
  VARIANT (not part of make reproduce; calibration modes, docs/periscope_depth.md): the sea of the shipped reports before issue 20: per_case calibration, baseline structure (docs/sea_study.md). Table 18 cites its claim count beside the default sea's.
  Table 15: basic MIMO sliding mode (Eq. 209-219) optimised in each sea case (Eq. 220-221):
  design variables the theta and z rows of S, eta1, eta2, H and F; objective the RMS of depth
  about its own mean; constraint real(eig(A22 - A21 S2^T)) < E. Waves: the rebuilt model
  (Chapter III is not in the seed) with scales calibrated per case on the Table 15 initial design.
model: ../../../models/suboff_6kt.yaml
reference: ../../../reference/thesis_tables.yaml
table: 15
scheme: smc_basic
waves:
  components: 32
  seed_base: 1               # seeds: ss3_head 1 (as Figures 35-36), ss3_beam 2, ss4_head 3, ss4_beam 4
  cases: [ss3_head, ss3_beam, ss4_head, ss4_beam]
calibration:                 # shared by Tables 16-18 and Figures 37-39 (sea_from / sources)
  protocol: &reporting
    z_cmd_ft: 55.0
    start: trimmed
    settle_s: 100.0
    t_end_s: 400.0
    sample_dt_s: 0.5
    rtol: 1.0e-6
    max_step_s: 1.0
  mean_tolerance_ft: 0.01
  rms_tolerance_ft: 0.01
  max_iterations: 20
  # Table 15 initial designs and their printed mean depth / RMS error (the calibration
  # targets), copied from the printed Table 15.
  designs:
    ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], mean_depth_ft: 53.46, rms_error_ft: 1.48}
    ss3_beam: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], mean_depth_ft: 49.55, rms_error_ft: 3.37}
    ss4_head: {S_lower: [[-0.1388, 1.377], [0.0191, -0.0694]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], mean_depth_ft: 52.83, rms_error_ft: 1.63}
    ss4_beam: {S_lower: [[-0.0932, 1.7281], [0.0170, -0.0903]], eta: [0.0445, 0.0445], phi: [1, 1], H_F_klb: [20, 0], mean_depth_ft: 54.53, rms_error_ft: 2.75}
optimisation:
  objective: rms_about_mean  # Table 15 (Eq. 220)
  max_real_eigenvalue: -0.01 # E
  search_protocol:
    z_cmd_ft: 55.0
    start: trimmed
    settle_s: 100.0
    t_end_s: 400.0
    sample_dt_s: 0.5
    rtol: 1.0e-4
    max_step_s: 1.0
  reporting_protocol: *reporting
  max_evaluations: 120
  xtol_rel_scaled: 1.0e-3
  initial_step_scaled: 1.0
  threads: 2
# Realisation spread (realisation_spread.h): the initial, the optimised and the printed
# optimised designs again in 16 realisations of each case's sea, seeds s, s + 1000, ...
# (member 0 = the case's own realisation), to show how much one 300-s realisation decides.
realisation_spread:
  realisations: 16
  seed_stride: 1000
# The printed initial values of Table 15, copied from the thesis table (K follows from S).
initial_designs:
  ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0]}
  ss3_beam: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0]}
  ss4_head: {S_lower: [[-0.1388, 1.377], [0.0191, -0.0694]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0]}
  ss4_beam: {S_lower: [[-0.0932, 1.7281], [0.0170, -0.0903]], eta: [0.0445, 0.0445], phi: [1, 1], H_F_klb: [20, 0]}
# The printed OPTIMISED designs of Table 15, copied from the thesis table: they are evaluated
# in the rebuilt sea beside the pipeline's own optimum (docs/rebuilt.md).
printed_optimised_designs:
  ss3_head: {S_lower: [[-0.0816, 1.7244], [0.0205, -0.1203]], eta: [0.0488, 0.0510], phi: [1, 1], H_F_klb: [19.9, 0]}
  ss3_beam: {S_lower: [[-0.0196, 1.884], [0.0037, -0.0208]], eta: [0.0457, 0.0457], phi: [1, 1], H_F_klb: [19.6, 0.0]}
  ss4_head: {S_lower: [[-0.1525, 1.3761], [0.0176, -0.0759]], eta: [0.0501, 0.0501], phi: [1, 1], H_F_klb: [20.0, 0]}
  ss4_beam: {S_lower: [[-0.0933, 1.7281], [0.0170, -0.0903]], eta: [0.0446, 0.0445], phi: [1, 1], H_F_klb: [20.0, 0]}
