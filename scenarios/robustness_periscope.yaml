name: robustness_periscope
kind: ensemble
description: >-
  Robustness at periscope depth (docs/robustness.md): sea state 3 head seas at six knots, the
  printed optimised two-plane (bow and stern) sliding mode designs of Tables 15-17 (basic,
  feedforward, integral), the pipeline's own optima of those tables and the three full-state
  baselines of Table 18 (rebuilt LQR, the pipeline's optima), each designed on the nominal
  model, run on plants whose hydrodynamic coefficients (rows w', q' of A and B) are nominal
  or drawn with relative normal spreads of 10 % and 20 %, each member in its own realisation
  of the sea (the same plants and seas for every design). The chapter: in sea state 3 "it
  should be very possible to maintain depth within one foot of ordered depth".
model: ../models/suboff_6kt.yaml
ensemble:
  members: 6                  # fits make reproduce's 60-s budget (one periscope member of one design costs ~16 ms of CPU with libm loads); full size below
  full_size_members: 10000
  seed: 20261215
  periscope:
    summary_from: table18.yaml  # Tables 15-17 (designs, sea, calibration) and the full-state rows
    case: ss3_head
    sea_per_member: true        # member i's realisation seed from (seed, i) (Stream::kSea)
    # protocol: the reporting protocol of Table 15 (z_cmd 55 ft, trimmed start, 100-400 s)
  metrics:
    window_from_s: 100          # Table 15's settle_s: numbers over 100-400 s
    within_band_ft: 1.0         # "within one foot of ordered depth"
    within_required_fraction: 0.95
    broach_depth_ft: 45         # a stated choice (sail and hull heights are not in the seed): 10 ft above the ordered 55 ft
    settle_window_s: 100        # (not a claim here: the boat never settles in waves)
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
        In sea state 3 "it should be very possible to maintain depth within one foot of ordered
        depth": checked as |z - 55 ft| <= 1 ft for at least 95 % of the 300-s window on at least
        90 % of the members (plants and seas).
      quantity: within
      at_least: 0.9
      designs: [T15 printed, T16 printed, T17 printed, T15 pipeline, T16 pipeline, T17 pipeline]
    - text: >-
        The same for the full-state baselines of Table 18 (the chapter's comparison).
      quantity: within
      at_least: 0.9
      designs: [full_state, full_state_feedforward, full_state_integral]
    - text: >-
        The boat stays below the broach depth (45 ft) on at least 99 % of the members.
      quantity: not_broached
      at_least: 0.99
      designs: [T15 printed, T16 printed, T17 printed, T15 pipeline, T16 pipeline, T17 pipeline,
                full_state, full_state_feedforward, full_state_integral]
  designs:
    - {label: T15 printed, mimo: {table: 15, design: printed_optimised}}
    - {label: T16 printed, mimo: {table: 16, design: printed_optimised}}
    - {label: T17 printed, mimo: {table: 17, design: printed_optimised}}
    - {label: T15 pipeline, mimo: {table: 15, design: optimised}}
    - {label: T16 pipeline, mimo: {table: 16, design: optimised}}
    - {label: T17 pipeline, mimo: {table: 17, design: optimised}}
    - {label: full_state, mimo: {table: 18, scheme: full_state, design: optimised}}
    - {label: full_state_feedforward, mimo: {table: 18, scheme: full_state_feedforward, design: optimised}}
    - {label: full_state_integral, mimo: {table: 18, scheme: full_state_integral, design: optimised}}
