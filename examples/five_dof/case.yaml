# quell run examples/five_dof/case.yaml -o out/five_dof
# The thesis's 5-DOF arm (Appendix M, 30 modes): base force (disturbance) and the joint-2 and
# joint-3 torques, end-effector displacement; the thesis's BMDC (modes 1, 2, 4 kept as rigid, two
# balanced modes: 10 states) and the modal "Truncated" model of 10 states compared with the
# Newmark reference (thesis Table 3.6).
title: 5-DOF manipulator (thesis Appendix M, Table 3.6)
model:
  source: fivedof_modes.csv
  zeta: 5.0e-5
  inputs: ["d=dof1:disturbance", m2=dof6, m3=dof7]
  outputs: [tip=dof3]
reduction:
  method: matchdc
  order: 10
  rigid: [1, 2, 4]
  truncated_order: 10
excitation:
  input: d
  dt: 5.0e-5
  duration: 0.2
  sines: [[1500, 25, 0], [500, 60, 1]]
