# quell run examples/five_dof_arm/case.yaml -o out/five_dof_arm
# quell sweep examples/five_dof_arm/case.yaml --over q3=-30:15:30deg --over q4=-0.9:0.325:0.4 -o arm.db
# quell's own 5-DOF arm (arm.yaml, calibrated to thesis Table 2.2) on a vehicle: the terrain moves
# its base vertically, the joint-3 moment damps the end effector's vertical vibration relative to
# the base. Sensors and actuators as examples/five_dof (the thesis's 5-DOF arm, Appendix M): the
# disturbance at the base, the moments of joints 2 and 3 across their hinges, the end effector's
# vertical displacement; here the base is clamped to the vehicle (Table 2.2's fixed base), so the
# terrain is the base's enforced acceleration. README.md: the worst pose over q3 × q4.
title: quell's 5-DOF arm under ISO 8608 terrain (class B, 5 km/h)
model:
  source: arm.yaml
  modes: 20
  zeta: 0.02                     # assumed (the thesis's 5e-5 is of an undamped FE model)
  pose: {q3: 0deg, q4: 0.0}      # the pose of Table 2.2; `quell sweep --over q3=… --over q4=…`
  inputs: ["ab=base(uz):disturbance", "m2=torque(swing@0:ry, shoulder:ry)",
           "m3=torque(elbow:ry, swing@L:ry)"]
  outputs: ["tip=ee:uz:rel"]
# LQG (MATLAB lqg) with the joint-3 moment on the full 40-state plant: joint 2 is in effect rigid
# in the calibrated model (hinge 2 at 1.4e10 N·m/rad), so its moment moves nothing.
controller:
  type: lqg
  control_input: m3
  q_output: 1.0e16
  r: 1
  qn: 1.0e8
  rn: 1.0e-10
# The study's terrain (docs/hardware.md, tests/hardware/test_feasible_design.cpp): ISO 8608 class
# B at 5 km/h, 0.1–2.83 cycles/m, waviness 2, seed 2026, 4 s at 1 kHz; its exact acceleration
# (m/s²), the column zb_acc of
#   quell excite iso8608 --class B --speed 1.388888889 --nmin 0.1 --fs 1000 --duration 4 \
#     --derivatives --seed 2026 --name zb -o terrain.csv
disturbance:
  input: ab
  signal: csv
  file: terrain.csv
  column: zb_acc
  dt: 1.0e-3
  duration: 4
vibration:
  fmin: 0.1
  fmax: 200
