name: robustness_depth_step
kind: ensemble
description: >-
  Robustness of the approach to periscope depth (Figures 35-36; docs/robustness.md): a step in
  commanded depth from 140 ft to 50 ft at t = 20 s in sea state 3 head seas, trimmed 25 klb
  heavy with no moment correction, for the basic two-plane sliding mode law of Figure 35 (the
  printed Table 15 initial design of ss3_head, Eq. 216-219) and the pipeline's Table 15 optimum,
  against full-state feedback (Table 18's rebuilt LQR: its initial weights and its optimum),
  each designed on the nominal model, on plants whose hydrodynamic coefficients are nominal or
  drawn with relative normal spreads of 10 % and 20 %, each member in its own realisation of
  the sea. The chapter: sliding mode control is "much more robust in response to step changes
  in commanded depth" than full-state feedback; the approach shows no overshoot and a largest
  trim angle of about ten degrees.
model: ../models/suboff_6kt.yaml
ensemble:
  members: 6                  # fits make reproduce's 60-s budget (wave loads cost ~1.3 us per call today); full size below
  full_size_members: 10000
  seed: 20261216
  periscope:
    summary_from: table18.yaml  # Tables 15-17 (designs, sea, calibration) and the full-state rows
    case: ss3_head
    sea_per_member: true
    approach:                   # as figure35.yaml
      start_depth_ft: 140.0
      target_depth_ft: 50.0
      step_time_s: 20.0
      t_end_s: 700.0
      mean_from_s: 400.0
      heavy_klb: 25.0
      shift_aft_klb: 0.0
      sample_dt_s: 0.25
      rtol: 1.0e-6
      max_step_s: 0.5
  metrics:
    window_from_s: 400          # the mean window at periscope depth (Figure 35: 400-700 s)
    within_band_ft: 1.0
    within_required_fraction: 0.95
    broach_depth_ft: 40         # a stated choice (sail and hull heights are not in the seed): 10 ft above the ordered 50 ft
    settle_window_s: 300        # (unused for approach members: `settled` is "no overshoot")
    settle_band_ft: 0.05
    divergence_ft: 1000
  cases:
    - label: "nominal"
      spread: {distribution: normal, blanket: 0.0}
    - label: "10 %"
      spread: {distribution: normal, blanket: 0.10}
    - label: "20 %"
      spread: {distribution: normal, blanket: 0.20}
  claims:
    - text: >-
        The approach shows no overshoot (Figure 35): the boat never rises above its mean
        periscope depth by more than the wave band there, on at least 90 % of the members.
      quantity: no_overshoot
      at_least: 0.9
      designs: [smc_figure35, smc_T15_pipeline, full_state_initial, full_state_T18_pipeline]
  comparisons:
    - text: >-
        Sliding mode is "much more robust in response to step changes in commanded depth" than
        full-state feedback: on the same plant and sea, the sliding mode law overshoots less,
        on more than half of the members.
      quantity: overshoot_ft
      design: smc_figure35
      against: [full_state_initial, full_state_T18_pipeline]
      at_least: 0.5
    - text: >-
        The same for the largest trim angle during the depth change (Figure 36: about ten degrees
        for sliding mode).
      quantity: max_abs_pitch_rad
      design: smc_figure35
      against: [full_state_initial, full_state_T18_pipeline]
      at_least: 0.5
  designs:
    - {label: smc_figure35, mimo: {table: 15, design: initial}}
    - {label: smc_T15_pipeline, mimo: {table: 15, design: optimised}}
    - {label: full_state_initial, mimo: {table: 18, scheme: full_state, design: initial}}
    - {label: full_state_T18_pipeline, mimo: {table: 18, scheme: full_state, design: optimised}}
