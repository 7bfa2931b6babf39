name: figure32
kind: simulation
description: >-
  Figure 32: the moment disturbance of Figure 28 (M_d = 0.001 rad/s^2) under the
  stern-plane sliding mode law with integral control on depth (Eq. 194-203, printed law
  Eq. 201-202), for a sweep of eta/eta_crit around the critical gain (printed 0.0484).
model: ../models/suboff_6kt.yaml
reference: ../reference/thesis_tables.yaml
controller:
  family: sliding_mode
  variant: integral            # zI' = z - z_cmd (Eq. 194), states [w, q, theta, z, zI]
  planes: [stern]
  law:
    source: printed            # Eq. 201-202
    S_T: [[1.0, -49.8158, -12.772, 0.1058, 0.0035]]
    K: [[-1.6009, 161.0589, 24.8185, -0.0984, 0.0]]
  phi: [1.0]
  delta_max_rad: 0.4           # Eq. 203
disturbance: {F_d: 0.0, M_d: 0.001}    # constant, on from t = 0
simulation:
  duration_s: 1500
  duration_reason: >-
    the integral law settles more slowly than the basic law (the added zI state and, for
    eta/eta_crit >= 2, the oscillation the thesis notes) and the windup runs below critical
    need their last 20 % past their own transient; 1500 s lets every run settle within the
    1e-3 cross-check tolerance. The path plot shows only the first 3000 ft (about 300 s),
    as the thesis does.
  sample_dt_s: 0.5
  rtol: 1.0e-6
  atol: 1.0e-8
  initial_state: {w: 0.0, q: 0.0, theta_deg: 0.0, z: 0.0, x_e: 0.0, zI: 0.0}
runs:
  eta_crit_mode: consistent    # the runs integrate the full nonlinear equations
  published_eta_crit: integral_eta_crit.moment
  checked_eta_crit_mode: consistent
  eta_crit_tolerance_percent: 3
  cases:
    - {eta_over_eta_crit: 0.5}
    - {eta_over_eta_crit: 0.9}
    - {eta_over_eta_crit: 1.1}
    - {eta_over_eta_crit: 2}
    - {eta_over_eta_crit: 3}
    - {eta_over_eta_crit: 4}    # does not settle here: a sustained oscillation with the planes at +-0.4 rad
crosscheck:
  relative: 1.0e-3
  absolute: 1.0e-4
  drift_window_fraction: 0.2
figure:
  number: 32
  title: "Figure 32. Nonlinear simulation of moment disturbance using sliding mode integral control"
  x_max_ft: 3000
