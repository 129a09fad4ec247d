# quell's own 5-DOF arm (issue 20) with joint 2 as a parallelogram (four-bar) linkage: the swing
# arm and a parallel rod, pinned at both ends, between the column and the upper arm, so that the
# upper arm (the coupler) moves without rotating when joint 2 turns (thesis Table J.3, mode 2).
# Otherwise the arm of arm.yaml, with its calibrated constants (not yet its own). Every dimension is
# assumed: README.md. The loop's kinematics at other poses is not modelled (the joint variables
# are a serial chain): q1, q2, q3 are held at the pose of Table 2.2 (range [0, 0]).
# Axes: z up, x along the upper arm at the pose of Table 2.2, y lateral.
dimension: 3d
mechanisms: 0
lateral_axis: {frame: q1, axis: [0, 1, 0]}  # out of the arm's vertical plane x–z, yawing with q1
materials:
  steel: {E: 2.0e11, rho: 7850, nu: 0.3}        # Table 2.1, structural steel
  aluminium: {E: 7.1e10, rho: 2770, nu: 0.33}   # Table 2.1, aluminium alloy
sections:
  column: {A: 0.002736, Iy: 1e-06, Iz: 1.97e-06, J: 0.01}
  swing: {A: 0.00096, Iy: 1.336e-07, Iz: 1.378e-05, J: 2.294e-06}
  outer: {A: 0.001024, Iy: 4.502e-06, Iz: 2.378e-06, J: 0.0001}
  inner: {A: 0.0008192, Iy: 1.21e-06, Iz: 2.428e-07, J: 4.479e-05}
  screw: {A: 0.0002, Iy: 1.193e-08, Iz: 1.022e-08, J: 6.4e-09}
  lever: {A: 0.0012, Iy: 1e-05, Iz: 1e-05, J: 1e-05}  # column stub and upper-arm tail of the loop
  rod: {A: 0.0003, Iy: 1e-08, Iz: 1e-08, J: 1e-08}     # the parallel link, pinned at both ends
  bracket: {A: 0.0012, Iy: 1e-05, Iz: 1.084e-08, J: 8e-07}
  effector: {A: 0.0002249, Iy: 1.366e-09, Iz: 6.038e-09, J: 1.2e-08}
joint_variables:
  q1: {type: revolute, axis: [0, 0, 1], range: [0deg, 0deg]}
  q2: {type: revolute, parent: q1, origin: [0, 0, 0.6], axis: [0, 1, 0], range: [0deg, 0deg],
       joint: hinge2}
  q3: {type: revolute, parent: q2, origin: [0.3, 0, 0.4], axis: [0, 1, 0], range: [0deg, 0deg],
       joint: hinge3}
  q4: {type: prismatic, parent: q3, axis: [1, 0, 0], range: [-0.9, 0.4]}
  q5: {type: revolute, parent: q4, origin: [2.6, 0, 0], axis: [0, 1, 0], range: [-90deg, 90deg],
       joint: hinge5}
nodes:
  base: [0, 0, 0]
  shoulder: {frame: q1, at: [0, 0, 0.6]}
  elbow: {frame: q2, at: [0.3, 0, 0.4]}
  pivot_low: {frame: q1, at: [-0.15, 0, 0.6]}
  pivot_high: {frame: q3, at: [-0.15, 0, 0]}
  outer_tip: {frame: q3, at: [1.5, 0, 0]}
  screw_root: {frame: q3, at: [0, 0, -0.06]}
  screw_tip: {frame: q3, at: [1.5, 0, -0.06]}
  inner_root: {frame: q4, at: [1.0, 0, 0]}
  inner_tip: {frame: q4, at: [2.6, 0, 0]}
  ee: {frame: q5, at: [0.3, 0, 0]}
links:
  column: {from: base, to: shoulder, material: steel, section: column, elements: 6}
  swing: {from: shoulder, to: elbow, material: steel, section: swing, elements: 5}
  stub: {from: shoulder, to: pivot_low, material: steel, section: lever, elements: 1}
  rod: {from: pivot_low, to: pivot_high, material: steel, section: rod, elements: 5}
  tail: {from: elbow, to: pivot_high, material: steel, section: lever, elements: 1}
  outer: {from: elbow, to: outer_tip, material: aluminium, section: outer, elements: 15}
  inner: {from: inner_root, to: inner_tip, material: aluminium, section: inner, elements: 16}
  bracket_rear: {from: elbow, to: screw_root, material: steel, section: bracket, elements: 1,
                 part: ball_screw}
  bracket_front: {from: outer_tip, to: screw_tip, material: steel, section: bracket, elements: 1,
                 part: ball_screw}
  screw: {from: screw_root, to: screw_tip, material: steel, section: screw, elements: 15,
          part: ball_screw}
  effector: {from: inner_tip, to: ee, material: aluminium, section: effector, elements: 3}
joints:
  hinge2: {type: revolute, node: shoulder, release: [swing], stiffness: 1.447e+10}
  hinge3: {type: revolute, node: elbow, release: [swing], stiffness: 6.377e+05}
  pin_low: {type: revolute, node: pivot_low, release: [rod], axis: [0, 1, 0]}
  pin_high: {type: revolute, node: pivot_high, release: [rod], axis: [0, 1, 0]}
  hinge5: {type: revolute, node: inner_tip, release: [effector], stiffness: 6.922e+05}
  telescope: {type: prismatic, outer: outer, inner: inner, translation: 2.819e+05, torsion: 1.0e4,
              drive: 2.0e7}
supports:
  base: fixed
masses:
  - {at: shoulder, mass: 1.329}     # joint-2 stepper motor and gearbox
  - {at: elbow, mass: 0.3957}        # joint-3 stepper motor and gearbox
  - {at: screw_root, mass: 0.0112}   # the ball screw's motor
  - {at: inner_tip, mass: 0.6152}    # joint-5 motor
  - {at: ee, mass: 0.3083}           # the sensor
points:
  mid_arm: outer@L/2
