# Full-scale SUBOFF-form submarine at six knots, vertical plane.
# Decoded from the chapter (docs/model.md); units are feet, seconds, radians.
# States [w (ft/s), q (rad/s), theta (rad), z (ft, down)]; controls [bow, stern] plane angles (rad).
name: suboff_6kt
speed_ft_s: 1
speed_ft_s: 10.1269            # u = 6 kn x 1.68781 ft/s per kn (Eq. 185: A[3][2] = -u)
# Linear state matrix at six knots (Eq. 185, 200, 215). Rows w', q', theta', z'.
# In the nonlinear model (Eq. 169-173) column theta of rows w', q' multiplies sin(theta);
# rows theta', z' are replaced by the exact kinematics.
A:
  - [-0.0179,  3.7101,   0.0196, 0.0]
  - [ 0.0006, -0.0680,  -0.0034, 0.0]
  - [ 0.0,     1.0,      0.0,    0.0]
  - [ 1.0,     0.0,    -10.1269, 0.0]
# Control matrix, columns [bow, stern] (Eq. 215-217; the stern column is B of Eq. 185).
# The bow column was recovered from Ks = -(S^T B)^-1 of Eq. 217 (docs/decoding.md).
B:
  - [-0.0628,  -0.1009]
  - [ 0.00077, -0.00272]
  - [ 0.0,      0.0]
  - [ 0.0,      0.0]
delta_max_rad: 0.4             # plane limit |delta| <= 0.4 rad (Eq. 188, 197, 213-214)
# Second-order terms of Eq. 169-170 / 204-205: w' += g1 q|q| + c1 q w, q' += g2 q|q| + c2 q w.
# The seed prints their form but not their values (Chapter I is not in the seed): 0 here.
second_order:
  g1_ft_per_rad2: 0.0          # w' per q|q|
  c1_per_rad: 0.0              # w' per q w
  g2_per_rad: 0.0              # q' per q|q|
  c2_per_ft: 0.0               # q' per q w
  source: "none: Chapter I of the thesis is not in the seed; all four set to 0"
# Maps the disturbance accelerations [F_d (ft/s^2), M_d (rad/s^2)] to [force (lb), moment (lb ft)]
# (docs/model.md, from the two pairs printed in the seed: 43 klb, 220.4 klb ft -> F_d = 0.05;
# 5 klb, 4573 klb ft -> M_d = 0.001).
disturbance_inertia:
  - [8.6e5,   5.0e6]               # slug,    slug ft
  - [4.408e6, 4.573e9]             # slug ft, slug ft^2
# Trim (Chapter IV is not in the seed): H acts at the centre of buoyancy (no moment);
# F (ballast moved forward to aft) gives a moment F * lever. The lever arm is an assumption:
# a trim tank spacing of half the hull length (about 147 ft) split about the centre.
trim:
  shift_lever_ft: 147.0
# Hull used by the rebuilt wave model (docs/rebuilt.md): SUBOFF proportions.
hull:
  length_over_diameter: 8.6
  bow_end_fraction: 0.23        # bow from 0 to 23 % of length
  parallel_end_fraction: 0.74   # parallel middle body to 74 %, tail to 100 %
  water_density_slug_ft3: 1.9905
  gravity_ft_s2: 32.174
