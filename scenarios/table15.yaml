name: table15
kind: optimisation
description: >-
  Table 15: basic MIMO sliding mode (Eq. 209-219) optimised in each sea case (Eq. 220-221):
  design variables the theta and z rows of S, eta1, eta2, H and F; objective the RMS of depth
  about its own mean; constraint real(eig(A22 - A21 S2^T)) < E. Waves: the rebuilt model
  (Chapter III is not in the seed) in the sea the sea study chose by held-out prediction
  (docs/sea_study.md, reports/studies/sea_study): H4a / none, the control held over fixed 0.1-s
  RK4 steps and unit wave scales, so nothing is fitted and every cell is a prediction. The sea of
  the reports before (per_case) is scenarios/variants/sea_per_case/.
model: ../models/suboff_6kt.yaml
reference: ../reference/thesis_tables.yaml
table: 15
scheme: smc_basic
waves:
  components: 32
  seed_base: 1               # seeds: ss3_head 1 (as Figures 35-36), ss3_beam 2, ss4_head 3, ss4_beam 4
  cases: [ss3_head, ss3_beam, ss4_head, ss4_beam]
  structure: {control_hold_s: 0.1}   # H4a (docs/sea_study.md): the law's output held over fixed 0.1-s RK4 steps
calibration:                 # shared by Tables 16-18 and Figures 37-39 (sea_from / sources)
  protocol: &reporting
    z_cmd_ft: 55.0
    start: trimmed
    settle_s: 100.0
    t_end_s: 400.0
    sample_dt_s: 0.5
    rtol: 1.0e-6
    max_step_s: 1.0
  mode: none                 # unit scales: the chosen sea (docs/sea_study.md); nothing is fitted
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
  # The Table 16 and 17 initial designs and their printed mean depth / RMS error (about the
  # command), copied from the printed tables: the held-out cells of the sea's score (sea_score.h).
  designs_table16:
    ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], w_co_rad_s: 0.25, mean_depth_ft: 55.28, rms_error_ft: 0.4181}
    ss3_beam: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], w_co_rad_s: 0.25, mean_depth_ft: 54.99, rms_error_ft: 1.50}
    ss4_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], w_co_rad_s: 0.25, mean_depth_ft: 55.10, rms_error_ft: 1.01}
    ss4_beam: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], w_co_rad_s: 0.25, mean_depth_ft: 53.41, rms_error_ft: 7.04}
  designs_table17:
    ss3_head: {S_lower: [[-0.1038, 1.7582], [0.0179, -0.1038], [0.0005, -0.0031]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], mean_depth_ft: 54.82, rms_error_ft: 0.4671}
    ss3_beam: {S_lower: [[-0.1038, 1.7582], [0.0179, -0.1038], [0.0005, -0.0031]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], mean_depth_ft: 54.80, rms_error_ft: 1.47}
    ss4_head: {S_lower: [[-0.1038, 1.7582], [0.0179, -0.1038], [0.0005, -0.0031]], eta: [0.025, 0.025], phi: [1, 1], H_F_klb: [20, 0], mean_depth_ft: 55.00, rms_error_ft: 0.707}
    ss4_beam: {S_lower: [[-0.1038, 1.7582], [0.0179, -0.1038], [0.0005, -0.0031]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], mean_depth_ft: 54.73, rms_error_ft: 13.3}
  # How the sea is scored in the Table 15-18 reports (sea_score.h): the designs above in 16
  # realisations of each case and Figure 35's approach; every cell a prediction under none.
  score: {realisations: 16, seed_stride: 1000, cross_validate: false, approach_from: figure35.yaml}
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
# Replicate searches (replicates.h; docs/periscope_depth.md): R whole optimisations per case and protocol, each
# with its own stream of realisations (fixed: one sea per search; redraw: a fresh sea per
# evaluation), and where the printed ratio optimised / initial RMS falls among them. make
# reproduce runs a reduced R; the full-size study (R = 64) is scenarios/variants/replicates/.
replicates:
  count: 2
  protocols: [fixed, redraw]
  # The committed full-size study (R = 64, commit 7300a84): cited per case in the report, read
  # from its result.json, never recomputed here (runner/full_study.h; its README.md).
  full_study: ../reports/studies/replicates_r64
  # The same study under optimiser: sqp (R = 64; items 5 and 7): cited beside it, with the verdict per
  # optimiser (runner/full_study.h; its README.md).
  full_study_sqp: ../reports/studies/replicates_sqp_r64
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
