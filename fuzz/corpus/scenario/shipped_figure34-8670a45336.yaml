name: figure34
kind: block_diagram
description: >-
  Figure 34: the SIMULINK model of the submarine with wave forces and trim, redrawn from the
  problem that the approach to periscope depth of Figure 35 integrates: the bow-and-stern-plane
  sliding mode law (Eq. 209-214), the nonlinear plant (Eq. 204-208), the rebuilt wave forces
  (first order and suction, docs/rebuilt.md, with the calibrated scales of that report)
  and the rebuilt trim (25 klb heavy, no moment correction), and the commanded-depth step.
model: ../models/suboff_6kt.yaml
diagram:
  figure: 34
  title: "Figure 34. SIMULINK model of submarine with wave forces and trim"
  of: figure35.yaml          # the scenario whose loop is drawn (kind approach)
