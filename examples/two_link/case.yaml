# quell run examples/two_link/case.yaml -o out/two_link
# The thesis's two-link two-joint manipulator (Appendix L, 20 modes): joint-1 torque, disturbance
# force on link 1, joint-2 torque, tip displacement; BMDC of 8 states (2 rigid + 2 balanced modes)
# and the modal "Truncated" model of 8 states against the Newmark reference (thesis Table 3.5).
title: Two-link two-joint manipulator (thesis Appendix L, Table 3.5)
model:
  source: twolink_modes.csv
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
