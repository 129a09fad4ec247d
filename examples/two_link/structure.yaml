# The two-link two-joint manipulator (2L2JM) of thesis section 3.2: two links of Table 3.1
# (1 m, 10 x 10 mm, steel), joint 1 a pin at the base, joint 2 a free revolute hinge; in the
# x-y plane. Two rigid-body modes. 42 Hermite elements per link: the first six flexible
# frequencies are within 1e-4 of the exact Euler-Bernoulli values (tests/modal/test_two_link).
# Master DOFs of the thesis: tip:uy (output), joint1:rz (joint-1 torque), disturbance:uy
# (force on link 1 at L/6), link2@0:rz (link 2's rotation at joint 2).
# Joint 2 is the joint variable q2 (link 2 is drawn in its frame): `quell modal structure.yaml
# --pose q2=30deg` is the arm bent by 30 degrees at joint 2 (docs/structure-format.md).
dimension: 2d
mechanisms: 2
materials:
  steel: {E: 2.0e11, rho: 7850, nu: 0.3}
sections:
  bar: {shape: rectangle, width: 0.01, height: 0.01}
joint_variables:
  q2: {type: revolute, origin: [1, 0], range: [-180deg, 180deg], joint: hinge2}
nodes:
  joint1: [0, 0]
  joint2: [1, 0]
  tip: {frame: q2, at: [1, 0]}
links:
  link1: {from: joint1, to: joint2, material: steel, section: bar, elements: 42}
  link2: {from: joint2, to: tip, material: steel, section: bar, elements: 42}
joints:
  hinge2: {type: revolute, node: joint2, stiffness: 0, damping: 0}
supports:
  joint1: pinned
points:
  disturbance: link1@L/6
