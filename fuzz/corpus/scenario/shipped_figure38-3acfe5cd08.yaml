name: figure38
kind: optimisation
description: >-
  Figure 38: response of the optimised sliding mode with disturbance feedforward (the Table 16 optimum,
  computed once per process and shared with that table) in sea state 3 head seas: depth with
  the command, and the bow and stern planes. Rebuilt waves, calibrated as in Table 15.
model: ../models/suboff_6kt.yaml
reference: ../reference/thesis_tables.yaml
figure: 38
sources: [table16.yaml]
case: ss3_head
