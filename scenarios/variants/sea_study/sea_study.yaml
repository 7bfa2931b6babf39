name: sea_study
kind: sea_study
description: >-
  Issue 20: which sea of Tables 15-18 predicts best out of sample. Every declared structure of the
  rebuilt sea (docs/sea_study.md: the baseline and the hypotheses H1-H7, declared at commit 513f1b5
  before any was scored) under every calibration (none, shared, per_case, joint with its
  leave-one-table-out cross-validation), scored on the printed initial designs of Tables 15-17 and
  Figure 35's approach, ranked by the held-out geometric-mean factor over the initial RMS of Tables
  16-17.
model: ../../../models/suboff_6kt.yaml
reference: ../../../reference/thesis_tables.yaml
sea_from: table15.yaml         # cases (N = 32, seeds 1-4), Tables 15-17 initial designs and targets, protocol
calibrations: [none, shared, per_case, joint]
hypotheses:                    # docs/sea_study.md
  baseline: {}
  H1: {law_measures: water_relative}
  H2: {suction_depth: at_command}
  H3: {feedforward_input: steady}
  H4a: {control_hold_s: 0.1}
  H4b: {control_hold_s: 0.5}
  H5: {plane_rate_limit_deg_s: 5}
  H6: {sea_state_periods: pierson_moskowitz}
  H7: {first_order_force: froude_krylov}
score:
  realisations: 16
  seed_stride: 1000
  approach_from: ../../figure35.yaml
threads: 2
