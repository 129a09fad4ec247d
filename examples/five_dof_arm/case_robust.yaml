# quell run examples/five_dof_arm/case_robust.yaml -o out/five_dof_arm_robust
# The LQG of case.yaml (the joint-3 moment on the end effector's vertical displacement relative to
# the base, designed at the pose of Table 2.2) analysed as issue 19 asks: a payload of 0–0.5 kg at
# the end effector (a mass at the tip's DOF, the exact LFT), and the model array over the pose —
# the arm's modes change with q3 and q4 in a way no LFT carries (`uncertainty.poses`: the model
# rebuilt at each pose, the same controller closed around it, the same analyses). README.md: the
# design holds only at its own pose, and there a 6 g payload destabilizes it.
title: quell's 5-DOF arm, the LQG of case.yaml under a payload and at other poses
model:
  source: arm.yaml
  modes: 20
  zeta: 0.02
  pose: {q3: 0deg, q4: 0.0}
  inputs: ["ab=base(uz):disturbance", "m2=torque(swing@0:ry, shoulder:ry)",
           "m3=torque(elbow:ry, swing@L:ry)"]
  outputs: ["tip=ee:uz:rel"]
controller:
  type: lqg
  control_input: m3
  q_output: 1.0e16
  r: 1
  qn: 1.0e8
  rn: 1.0e-10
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
uncertainty:
  parameters:
    - {name: payload, mass: tip, range: [0, 0.5]}
  samples: 50
  certify: true        # the payload's nominal is its range's end: a certified level search, 2 s
  poses: ["q3=-10:5:10deg", {q4: -0.1}, {q4: 0.1}]
