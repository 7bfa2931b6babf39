name: gain_audit
kind: gain_audit
description: >-
  Audit of Tables 15-17: for every printed sliding surface (initial and optimised, all four
  sea-state/heading cases) K^T and the sliding-surface eigenvalues are recomputed from the
  decoded model and set beside the printed ones; cells that disagree beyond the rounding
  of the printed digits are flagged as misprints.
model: ../models/suboff_6kt.yaml
reference: ../reference/thesis_tables.yaml
audit:
  tables: [table15, table16, table17]
  K_tolerance_percent: 0.5
  eigenvalue_tolerance: 0.001
