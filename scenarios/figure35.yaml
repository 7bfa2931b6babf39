name: figure35
kind: approach
description: >-
  Figure 35: path of the
  basic MIMO sliding mode law (Eq. 216-219) on a step in commanded depth from 140 ft to
  periscope depth (50 ft), sea state 3 head seas, trimmed 25 klb heavy with no moment
  correction. Wave forces: the rebuilt model (Chapter III is not in the seed) in the sea of
  table15.yaml (H4a / none, docs/sea_study.md).
model: ../models/suboff_6kt.yaml
reference: ../reference/thesis_tables.yaml
figure: 35
sea_from: table15.yaml       # the chapter's sea (structure, calibration none: docs/sea_study.md)
case: ss3_head               # seed 1, as Table 15's ss3_head
approach:
  start_depth_ft: 140.0
  target_depth_ft: 50.0
  step_time_s: 20.0
  t_end_s: 700.0
  mean_from_s: 400.0         # mean depth at periscope depth over t = 400-700 s
  heavy_klb: 25.0
  shift_aft_klb: 0.0         # no moment correction
  sample_dt_s: 0.25
  rtol: 1.0e-6
  max_step_s: 0.5
controller:
  scheme: smc_basic
  S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]]   # Eq. 216, rows theta, z
  eta: [0.05, 0.05]                                 # Eq. 218
  phi: [1.0, 1.0]                                   # Eq. 219
chapter_claims:              # what the chapter reports for this approach (text around Figures 35-36)
  max_trim_deg: 10.0         # "the maximum trim angle achieved was about ten degrees"
  max_trim_tolerance_deg: 2.0
  mean_depth_ft: 50.75       # "The average depth at periscope depth was 50.75 feet"
  mean_depth_tolerance_ft: 0.25
# Realisation spread (realisation_spread.h): the same approach in 16 realisations of the sea
# (seeds s + 1000 j; member 0 is the run of the figure), to show how much one realisation decides.
realisation_spread:
  realisations: 16
  seed_stride: 1000
