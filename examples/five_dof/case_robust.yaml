# quell run examples/five_dof/case_robust.yaml -o out/five_dof_robust
# The bundled 5-DOF design (case.yaml's controller: the roll-off H∞ on the 10-state BMDC model,
# measuring and weighing the tip relative to the base, dof3 − dof1) analysed under issue 19's
# uncertainty, as tests/robust/test_five_dof_robust.cpp: an end-effector payload of 0–2 kg (a mass
# at the tip's DOF, φ_tip φ_tipᵀ in the modal coordinates, nominal 0), the frequencies of modes 3
# and 4 ±5 % (ω² ∈ [(0.95ω)², (1.05ω)²], nominal the table's ω²: 52.18 and 59.34 rad/s) and their
# damping ratios 5e-5…0.02 (nominal the model's 5e-5). The relative output is the difference of the
# dof3 and dof1 rows in the LFT; mode 1, the free-base translation, stays exactly unseen (its
# states feed no other state and no output, with the payload too) and is removed: 58 states. The
# ranges grow about the nominals (docs/robust.md): the report's "robust" section gives the margin
# with the destabilizing values, μ over frequency, and the Monte-Carlo check.
title: 5-DOF manipulator, roll-off H∞ under payload, mode 3-4 frequencies and damping
model:
  source: fivedof_modes.csv
  zeta: 5.0e-5
  inputs: ["d=dof1:disturbance", m2=dof6, m3=dof7]
  outputs: [tip=dof3]
reduction:
  method: matchdc
  order: 10
  rigid: [1, 2, 4]
controller:
  type: hinf
  controls: [m2, m3]
  relative_to: dof1
  design_order: 10
  disturbance_scale: 2000
  weights:
    performance: 2.0e4
    effort: {dc: 0.01, crossover: 70, hf: 1000, order: 2, magnitude: geometric}
    noise: {dc: 1.0e-5, crossover: 150, hf: 1, magnitude: geometric}
disturbance:
  input: d
  signal: uniform
  amplitude: 2000
  hold: 0.01
  dt: 5.0e-4
  duration: 2
  seed: 2026
uncertainty:
  parameters:
    - {name: payload, mass: tip, range: [0, 2]}                       # kg at dof3, nominal 0
    - {name: w3^2, stiffness: 3, range: [2457.3992, 3001.9752]}       # (0.95, 1.05 × 52.181)²
    - {name: w4^2, stiffness: 4, range: [3178.4155, 3882.7735]}       # (0.95, 1.05 × 59.345)²
    - {name: zeta3, damping: 3, range: [5.0e-5, 0.02]}
    - {name: zeta4, damping: 4, range: [5.0e-5, 0.02]}
  samples: 200
  seed: 2026
