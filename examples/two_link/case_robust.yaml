# quell run examples/two_link/case_robust.yaml -o out/two_link_robust
# The joint-angle H∞ design of case_joint_angles.yaml (tip and both joint angles measured, 16-state
# BMDC design model) analysed under issue 19's uncertainty: a tip payload of 0–0.2 kg (a mass at
# the tip's DOF, φ_tip φ_tipᵀ in the modal coordinates) and the hinge-2 stiffness, mode 2's
# ω₂² = 1 (rad/s)² ± 50 % (the nearly free hinge of the table's rigid basis), as
# tests/robust/test_two_link_robust.cpp. The report's "robust" section: the robust stability
# margin with the destabilizing payload and stiffness, μ over frequency, the worst-case gain of
# d → tip against the nominal, the Monte-Carlo check (and the tip RMS of its stable plants).
title: Two-link two-joint manipulator, joint-angle H∞ design under payload and hinge stiffness
model:
  source: twolink_modes.csv
  zeta: 5.0e-5
  inputs: [tau1=hinge_rot, "d=L6_disp:disturbance", tau2=middle_rot]
  outputs: [tip=tip_disp, theta1=hinge_rot, theta2=middle_rot]
reduction:
  method: matchdc
  order: 8
  rigid: auto
controller:
  type: hinf
  controls: [tau1, tau2]
  output: tip
  measured: [theta1, theta2]
  design_order: 16
  disturbance_scale: 10
  weights:
    performance: 600
    effort: {dc: 0.05, crossover: 300, hf: 500, order: 2, magnitude: geometric}
    noise: [1.0e-5, 1.0e-4, 1.0e-4]
disturbance:
  input: d
  signal: uniform
  amplitude: 10
  hold: 0.01
  dt: 5.0e-4
  duration: 2
  seed: 2026
vibration:
  fmin: 0.1
  fmax: 300
uncertainty:
  parameters:
    - {name: payload, mass: tip, range: [0, 0.2]}      # kg at the tip, nominal 0
    - {name: k2, stiffness: 2, percent: 50}            # mode 2's ω² (nominal from the table: 1)
  samples: 200
  seed: 2026
  # The payload's nominal is its range's end: the margin holds on robstab's frequency grid
  # (3.758e-4). `certify: true` certifies it over every frequency, 3.054e-4 (upper bound
  # 3.7587e-4), by a level search of certified sweeps: 20-39 s against 2.6 s for the whole run.
