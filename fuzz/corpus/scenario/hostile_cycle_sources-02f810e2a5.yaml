name: figure37
kind: optimisation
description: >-
  Figure 37: response of the optimised basic sliding mode (the Table 15 optimum,
  computed once per process and shared with that table) in sea state 3 head seas: depth with
  the command, and the bow and stern planes. Rebuilt waves, calibrated as in Table 15.
model: ../models/suboff_6kt.yaml
reference: ../reference/thesis_tables.yaml
figure: 37
sources: [fuzz_input.yaml]
case: ss3_head
