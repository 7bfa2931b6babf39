name: figure28
kind: simulation
description: >-
  Figure 28: nonlinear simulation (Eq. 169-173) of the vertical-plane response to a pure
  moment disturbance M_d = 0.001 rad/s^2 (5 klb with 4,573 klb ft) under the stern-plane
  sliding mode law of Eq. 186-188, for six ratios of the switching gain to its critical value.
  Every run is cross-checked against the steady states of Table 13 (consistent mode).
model: ../models/suboff_6kt.yaml
reference: ../reference/thesis_tables.yaml
controller:
  family: sliding_mode
  variant: basic
  planes: [stern]
  law:
    source: printed            # Eq. 186-187
    S_T: [[1.0, -67.5592, -15.4082, 0.0830]]
    K: [[-0.2803, 84.8578, 7.06, 0.0]]
  phi: [1.0]                   # docs/control_laws.md
  delta_max_rad: 0.4           # Eq. 188
disturbance: {F_d: 0.0, M_d: 0.001}    # constant, on from t = 0
simulation:
  duration_s: 600
  duration_reason: >-
    the slowest sliding-surface eigenvalue of the law is -0.0504 1/s; after the reaching
    phase (under 150 s) 450 s more shrink the transient by exp(-22), far below the 1e-3
    cross-check tolerance, and the drifting runs have settled before the last 20 % (120 s)
    over which their drift rate is fitted. The path plot shows only the first 3000 ft
    (about 300 s), as the thesis does.
  sample_dt_s: 1.0e-4
  rtol: 1.0e-6
  atol: 1.0e-8
  initial_state: {w: 0.0, q: 0.0, theta_deg: 0.0, z: 0.0, x_e: 0.0}
runs:
  eta_crit_mode: consistent    # the runs integrate the full nonlinear equations
  published_eta_crit: table13.eta_crit
  checked_eta_crit_mode: as_printed
  eta_crit_tolerance_percent: 3
  cases:
    - {eta_over_eta_crit: 0}
    - {eta_over_eta_crit: 0.5}
    - {eta_over_eta_crit: 0.9}   # the sixth ratio (not in Table 13): just below critical, slowest drift
    - {eta_over_eta_crit: 1.1}
    - {eta_over_eta_crit: 2}
    - {eta_over_eta_crit: 4}
crosscheck:
  relative: 1.0e-3
  absolute: 1.0e-4
  drift_window_fraction: 0.2
figure:
  number: 28
  title: "Figure 28. Nonlinear simulation of vertical plane response to a pure moment disturbance"
  x_max_ft: 3000
  depth_min_ft: -250
  depth_max_ft: 25
