name: control_laws
kind: control_laws
description: >-
  The printed control laws re-derived from A, B and Q by Utkin's method (Eq. 130-146):
  stern planes alone (Eq. 186-187, with the QR transform), stern planes with integral
  control (Eq. 201-202), bow and stern planes (Eq. 215-217) and the initial integral
  surface of Table 17. Each printed coefficient is set beside the reproduced one.
model: ../models/suboff_6kt.yaml
reference: ../reference/thesis_tables.yaml
designs:
  - name: simo_basic
    equations: "Eq. 186-187"
    planes: [stern]
    integral: false
    law: {source: utkin_lqr, Q_diag: [100, 100, 100, 1]}
    printed: control_laws.simo_basic
    tolerance_percent: 2
  - name: simo_integral
    equations: "Eq. 201-202"
    planes: [stern]
    integral: true
    law: {source: utkin_lqr, Q_diag: [100, 100, 100, 1, 0.01]}
    printed: control_laws.simo_integral
    tolerance_percent: 2
  - name: mimo_basic
    equations: "Eq. 215-217"
    planes: [bow, stern]
    integral: false
    law: {source: utkin_lqr, Q_diag: [100, 100, 100, 1]}
    printed: control_laws.mimo_basic
    tolerance_percent: 2
  - name: mimo_integral_initial
    equations: "Table 17, initial values"
    planes: [bow, stern]
    integral: true
    law: {source: utkin_lqr, Q_diag: [100, 100, 100, 1, 0.001]}
    printed: table17.initial.ss3_head
    tolerance_percent: 2
