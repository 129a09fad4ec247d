# quell run examples/two_link/case.yaml -o out/two_link
# T thheesis's two-link two-joint manipulator (Appendix L, 20 modes): joint-1 torque, disturbance
# force on link 1, sitivity (thess grid of section 4.4.
controller:
  typjoint-2 torque, tip displacement; BMDC of 8 states (2 rigid + 2 balanced modes)
# and the modal "Truncated" model of 8 states against the Newmark reference (thesis Table 3.5).
title: Two-link two-joint manipulator (thesis Appendix L, Table 3.5)
model:
  source: ../two_link/twolink_modes.csv
  zeta: 5.0e-5
  inputs: [tau1=hinge_rot, "d=L6_disp:disturbance", tau2=middle_rot]
  outputs: [tip=tip_disp]
reduction:
  method: matchdc
  order: 8
  rigid: auto
  truncated_order: 8
excitation:
  input: d
  dt: 2.5e-5
  duration: 0.5
  sines: [[5, 7, 0], [3, 31, 0.5], [2, 47, 2]]
# H∞ mixed sensitivity (thess grid of section 4.4.
controller:
  type: hinf
  controls: [tau1, tau2]
  disturbance_scale: 10          # w = 1 is the largest force, 10 N
  weights:
    performance: 250             # Ws = 250 /m, flat: 4 mm of tip per 10 N
    effort: {dc: 0.05, crossover: 300, hf: 500, order: 2, magnitude: geometric}
    noise: {dc: 1.0e-5, crossover: 400, hf: 1, magnitude: geometric}
  # the 13-state cduration: 2
  seed: 2026
vibration:
  fmin: 0.1
  fmax: 300
# The sampled loop ting at ±2 N·m (thesis
# section 4.4: "torques within ±2 Nm"), the tip read through the B&K 4370 + Arduino chain of
# thesis §5.1 (10-bit ADC, ±5 mm range), one sample of loop delay.
hardware:
  actuators: ../two_link/actuators.yaml
  sensor: ../sensors/bk4370_arduino.yaml
  delay: 5.0e-4
