# quell run examples/two_link/case_joint_angles.yaml -o out/two_link_joints
# The thesis's two-link two-joint manipulator (Appendix L, 20 modes) with the H∞ design that meets
# the thesis's target (section 4.4: tip within ±4 mm, torques within ±2 N·m): the tip AND both
# joint angles measured (the steppers' step counts), designed on a 16-state BMDC model that keeps
# modes 1–8 (docs/hinf-designs.md, tests/control/test_two_link_hinf.cpp "Joint angles measured").
# The tip-only design of the thesis is case.yaml beside this file.
title: Two-link two-joint manipulator, tip and joint angles measured (thesis section 4.4 target)
model:
  source: ../two_link/twolink_modes.csv
  zeta: 5.0e-5
  inputs: [tau1=hinge_rot, "d=L6_disp:disturbance", tau2=middle_rot]
  outputs: [tip=tip_disp, theta1=hinge_rot, theta2=middle_rot]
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
# H∞ mixed sensitivity: the joint torques control; the tip (the performance output) and the two
# joint angles are measured; designed on the 16-state BMDC model of the control plant, verified
# on the full 40-state plant (FOL/FCL/ROL/RCL) under the seeded uniform [−10, 10] N force of
# case.yaml.
controller:
  type: hinf
  controls: [tau1, tau2]
  output: tip
  measured: [theta1, theta2]   # measured too, after the output (the controller reads all three)
  design_order: 16             # BMDC keeping modes 1–8 (up to 1676 rad/s)
  disturbance_scale: 10        # w = 1 is the largest force, 10 N
  weights:
    performance: 600           # Ws = 600 /m on the tip: 1.7 mm of tip per 10 N
    effort: {dc: 0.05, crossover: 300, hf: 500, order: 2, magnitude: geometric}
    noise: [1.0e-5, 1.0e-4, 1.0e-4]   # one per measured signal: 10 µm on the tip, 1e-4 rad per angle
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
