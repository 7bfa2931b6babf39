name: figure27
kind: block_diagram
description: >-
  Figure 27: the SIMULINK model of the sliding mode controller (Eq. 149), here the stern-plane
  law of Eq. 186-188 in its closed loop, redrawn from the problem that the simulation of
  Figure 28 integrates (its run at eta/eta_crit = 1.1): the sliding surface, the boundary-layer
  saturation (Eq. 147-148), the linear feedback K e and the switching term Ks eta satsign, the
  plane limit, the nonlinear plant (Eq. 169-173) and the constant moment disturbance.
model: ../models/suboff_6kt.yaml
diagram:
  figure: 27
  title: "Figure 27. SIMULINK model sliding mode controller"
  of: fuzz_input.yaml          # the scenario whose loop is drawn
  run: 3                     # its fourth run, eta/eta_crit = 1.1 (every run has the same blocks)
