name: table18
kind: comparison_summary
description: >-
  Table 18: optimised RMS depth error of basic, feedforward and integral sliding mode (the optima
  of Tables 15-17) and of full-state feedback with the same variants (Chapter IV is not in the
  seed: rebuilt as LQR on the same model), in the four sea cases; the chapter's claims checked.
model: ../models/suboff_6kt.yaml
reference: ../reference/thesis_tables.yaml
sources: [table15.yaml, table16.yaml, table17.yaml]   # sliding mode rows; sea and calibration of table15
full_state:
  H_F_klb: [20, 0]           # initial trim, as the sliding mode tables
  schemes:                   # initial Q = diag(100, 100, 100, 1) as Eq. 215 (integral: Q55 = 0.001); R = I (a choice: Chapter IV is not in the seed)
    full_state: {objective: rms_about_mean, log10_Q: [2, 2, 2, 0], R_diag: [1, 1]}
    full_state_feedforward: {objective: rms_about_command, log10_Q: [2, 2, 2, 0], R_diag: [1, 1], w_co_rad_s: 0.25}
    full_state_integral: {objective: rms_about_command, log10_Q: [2, 2, 2, 0, -3], R_diag: [1, 1]}
  optimisation:
    max_real_eigenvalue: -0.01   # E, on the closed-loop eigenvalues
    search_protocol:
      z_cmd_ft: 55.0
      start: trimmed
      settle_s: 100.0
      t_end_s: 400.0
      sample_dt_s: 0.5
      rtol: 1.0e-4
      max_step_s: 1.0
    reporting_protocol:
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
claims:
  mean_depth_tolerance_ft: 0.5   # "feedforward and integral control remove the mean depth error": |mean - 55| <= this
# Realisation spread (realisation_spread.h): each optimised design also in 16 realisations of
# its case's sea (the ensembles of tables 15-17), and the claims checked on those means too.
realisation_spread:
  realisations: 16
  seed_stride: 1000
# Which protocol of the search produced the printed ratios (docs/periscope_depth.md): the printed ratio
# optimised / initial RMS of every case of Tables 15-17 placed in that table's replicate searches
# (their `replicates` sections).
protocol_verdict: true
# The committed studies of Tables 15-18 under calibration.mode shared and none (docs/periscope_depth.md):
# their verdicts on the claims that compare cases are cited beside this table's per_case ones, read
# from their table18/result.json, never recomputed here (runner/calibration_study.h; their README.md).
# sea_per_case is the sea of the reports before issue 20 (per_case, baseline structure;
# scenarios/variants/sea_per_case): its claim count is the old sea's, this report's the new one's.
calibration_studies: [../reports/studies/sea_per_case, ../reports/studies/calibration_shared, ../reports/studies/calibration_none]
