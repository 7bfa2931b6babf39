name: table17
kind: optimisation
description: >-
  VARIANT (not part of make reproduce; calibration modes, docs/periscope_depth.md): the sea of the shipped reports before issue 20: per_case calibration, baseline structure (docs/sea_study.md). Table 18 cites its claim count beside the default sea's.
  Table 17: MIMO sliding mode with integral control on depth (Eq. 230-232, states w, q, theta,
  z, zI) optimised in each sea case (Eq. 233-234): design variables the theta, z and zI rows of
  S, eta1, eta2, H and F; objective the RMS of depth about the commanded depth; constraint
  real(eig(A22 - A21 S2^T)) < E. Sea and calibration as Table 15.
model: ../../../models/suboff_6kt.yaml
reference: ../../../reference/thesis_tables.yaml
table: 17
scheme: smc_integral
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
# The printed initial values of Table 17, copied from the thesis table (K follows from S).
initial_designs:
  ss3_head: {S_lower: [[-0.1038, 1.7582], [0.0179, -0.1038], [0.0005, -0.0031]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0]}
  ss3_beam: {S_lower: [[-0.1038, 1.7582], [0.0179, -0.1038], [0.0005, -0.0031]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0]}
  ss4_head: {S_lower: [[-0.1038, 1.7582], [0.0179, -0.1038], [0.0005, -0.0031]], eta: [0.025, 0.025], phi: [1, 1], H_F_klb: [20, 0]}
  ss4_beam: {S_lower: [[-0.1038, 1.7582], [0.0179, -0.1038], [0.0005, -0.0031]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0]}
# The printed OPTIMISED designs of Table 17, copied from the thesis table: they are evaluated
# in the rebuilt sea beside the pipeline's own optimum (docs/rebuilt.md).
printed_optimised_designs:
  ss3_head: {S_lower: [[-0.0106, 0.2485], [0.0195, -0.0202], [0.0002, -0.0010]], eta: [0.0468, 0.0464], phi: [1, 1], H_F_klb: [19.6, -0.1]}
  ss3_beam: {S_lower: [[-0.0233, 0.5120], [0.0197, -0.0152], [0.0001, -0.0007]], eta: [0.0461, 0.0453], phi: [1, 1], H_F_klb: [19.6, 0.0]}
  ss4_head: {S_lower: [[-0.0767, 1.5995], [0.0118, -0.0766], [0.0005, -0.0031]], eta: [0.025, 0.025], phi: [1, 1], H_F_klb: [20.0, 0.0]}
  ss4_beam: {S_lower: [[-0.1428, 3.7927], [0.0177, -0.0624], [0.0003, 0.0006]], eta: [0.0436, 0.0553], phi: [1, 1], H_F_klb: [19.4, -0.1]}
