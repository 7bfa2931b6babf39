name: table13
kind: steady_state
description: >-
  Table 13: steady states of the stern-plane sliding mode law (Eq. 186-188) under a pure
  moment disturbance M_d = 0.001 rad/s^2 (5 klb with 4,573 klb ft), for five ratios of the
  switching gain to its critical value, and the critical gain itself (printed 0.0661).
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
  phi: [1.0]                   # recovered from Table 13 z_ss (docs/decoding.md)
  delta_max_rad: 0.4           # Eq. 188
disturbance: {F_d: 0.0, M_d: 0.001}
steady_state:
  eta_over_eta_crit: [0, 0.5, 1.1, 2, 4]
  as_printed_sign_sigma: -1    # the sign of sigma the thesis takes on the saturated branch
compare:
  table: table13
  tolerance_percent: {eta_crit: 3, wss: 0.0001, q_ss: 3, theta_ss_deg: 3, z_ss: 3, delta_ss: 3, zdot_ss: 3}
