name: robustness_stern
kind: ensemble
description: >-
  Robustness of the stern-plane laws (basic Eq. 186-187, nonlinear feedforward Eq. 189-190,
  integral Eq. 201-202; each at twice its nominal critical switching gain) and an LQR
  stern-plane baseline (rebuilt) under a constant pure moment (M_d = 0.001 rad/s^2,
  Figures 28, 30, 32) and a pure force (F_d = 0.05 ft/s^2, Figures 29, 31, 33), over
  plants whose hydrodynamic coefficients (rows w', q' of A and B, Eq. 185) and trim load
  are drawn with relative normal spreads of 10 % and 20 %. Every law is designed on the
  nominal model; each member's plant is the same for every law. The chapter claims
  "reliable control given uncertain hydrodynamic coefficients".
model: ../models/suboff_6kt.yaml
ensemble:
  members: 200                # fits make reproduce's budget; full size below
  full_size_members: 10000
  seed: 18446744073709551615
  member_critical_gain: true
  simulation: {duration_s: 1500, sample_dt_s: 1.0, rtol: 1.0e-6, atol: 1.0e-8}   # Figures 32-33: the integral law needs 1500 s
  initial_state: {w: 0.0, q: 0.0, theta_deg: 0.0, z: 0.0, x_e: 0.0}
  metrics:
    window_from_s: 0
    within_band_ft: 1.0
    within_required_fraction: 0.95
    settle_window_s: 300
    settle_band_ft: 0.05
    divergence_ft: 1000
  cases:
    - label: "moment, 10 %"
      disturbance: {F_d: 0.0, M_d: 0.001}
      spread: {distribution: normal, blanket: 0.10, trim: 0.10}
    - label: "moment, 20 %"
      disturbance: {F_d: 0.0, M_d: 0.001}
      spread: {distribution: normal, blanket: 0.20, trim: 0.20}
    - label: "force, 10 %"
      disturbance: {F_d: 0.05, M_d: 0.0}
      spread: {distribution: normal, blanket: 0.10, trim: 0.10}
    - label: "force, 20 %"
      disturbance: {F_d: 0.05, M_d: 0.0}
      spread: {distribution: normal, blanket: 0.20, trim: 0.20}
  claims:
    - text: >-
        Sliding mode control gives "reliable control given uncertain hydrodynamic
        coefficients": each stern-plane law still settles on at least 90 % of the plants.
      quantity: settled
      at_least: 0.9
      designs: [basic, feedforward, integral]
    - text: >-
        The same, for the LQR stern-plane baseline (the chapter's comparison is with full
        state feedback).
      quantity: settled
      at_least: 0.9
      designs: [LQR]
  designs:
    - label: basic
      eta_over_eta_crit: 2
      controller:
        family: sliding_mode
        variant: basic
        planes: [stern]
        law: {source: printed, S_T: [[1.0, -67.5592, -15.4082, 0.0830]], K: [[-0.2803, 84.8578, 7.06, 0.0]]}
        phi: [1.0]
    - label: feedforward
      eta_over_eta_crit: 2
      controller:
        family: sliding_mode
        variant: feedforward_nonlinear
        planes: [stern]
        law: {source: printed, S_T: [[1.0, -67.5592, -15.4082, 0.0830]], K: [[-0.2803, 84.8578, 7.06, 0.0]]}
        phi: [1.0]
    - label: integral
      eta_over_eta_crit: 2
      controller:
        family: sliding_mode
        variant: integral
        planes: [stern]
        law: {source: printed, S_T: [[1.0, -49.8158, -12.772, 0.1058, 0.0035]], K: [[-1.6009, 161.0589, 24.8185, -0.0984, 0.0]]}
        phi: [1.0]
    - label: LQR
      controller:
        family: state_feedback
        variant: basic
        planes: [stern]
        law: {source: lqr, Q_diag: [100, 100, 100, 1], R_diag: [1]}
