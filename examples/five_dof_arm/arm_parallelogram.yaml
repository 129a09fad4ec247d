# quell's own 5-DOF arm (issue 20) with joint 2 as a parallelogram (four-bar) linkage: the swing
# arm and a parallel rod, pinned at both ends, between the column and the upper arm, so that the
# upper arm (the coupler) moves without rotating when joint 2 turns (thesis Table J.3, mode 2).
# Otherwise the arm of arm.yaml, calibrated on its own by `quell update` to Table 2.2 (fixed base
# and joints; the rod's pins stay free). Every dimension is assumed: README.md. The loop's
# kinematics at other poses is not modelled (the joint variables are a serial chain): q1, q2, q3
# are held at the pose of Table 2.2 (range [0, 0]).
# Axes: z up, x along the upper arm at the pose of Table 2.2, y lateral.
dimension: 3d
mechanisms: 0
lateral_axis: {frame: q1, axis: [0, 1, 0]}  # out of the arm's vertical plane x–z, yawing with q1
materials:
  steel: {E: 2.0e11, rho: 7850, nu: 0.3}        # Table 2.1, structural steel
  aluminium: {E: 7.1e10, rho: 2770, nu: 0.33}   # Table 2.1, aluminium alloy
sections:
  column: {A: 0.002736, Iy: 9.744e-07, Iz: 4.295e-06, J: 8.911e-06}
  swing: {A: 0.00096, Iy: 1.592e-07, Iz: 5.152e-07, J: 2.083e-06}
  outer: {A: 0.001038, Iy: 6.257e-06, Iz: 3.476e-06, J: 0.0008256}
  inner: {A: 0.0008407, Iy: 2.015e-05, Iz: 2.162e-07, J: 5.926e-05}
  screw: {A: 0.0002, Iy: 1.305e-08, Iz: 1.09e-08, J: 5.811e-09}
  lever: {A: 0.0012, Iy: 1.38e-07, Iz: 2.411e-09, J: 1.801e-05}  # column stub, upper-arm tail
  rod: {A: 0.0001568, Iy: 6.138e-09, Iz: 1.294e-10, J: 9.496e-09}  # the parallel link, pinned
  bracket: {A: 0.0012, Iy: 1.124e-05, Iz: 7.949e-09, J: 0.0003374}
  effector: {A: 3.665e-05, Iy: 1.219e-09, Iz: 8.667e-09, J: 1.51e-08}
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
  hinge2: {type: revolute, node: shoulder, release: [swing], stiffness: 1.424e+10}
  hinge3: {type: revolute, node: elbow, release: [swing], stiffness: 9.416e+04}
  pin_low: {type: revolute, node: pivot_low, release: [rod], axis: [0, 1, 0]}
  pin_high: {type: revolute, node: pivot_high, release: [rod], axis: [0, 1, 0]}
  hinge5: {type: revolute, node: inner_tip, release: [effector], stiffness: 5.01e+09}
  telescope: {type: prismatic, outer: outer, inner: inner, translation: 3.568e+05, torsion: 1.0e4,
              drive: 2.0e7}
supports:
  base: fixed
masses:
  - {at: shoulder, mass: 0}          # joint-2 stepper motor and gearbox
  - {at: elbow, mass: 0.3946}        # joint-3 stepper motor and gearbox
  - {at: screw_root, mass: 0.4239}   # the ball screw's motor
  - {at: inner_tip, mass: 0.7198}    # joint-5 motor
  - {at: ee, mass: 0.2706}           # the sensor
points:
  mid_arm: outer@L/2
