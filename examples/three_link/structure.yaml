# The two-link two-joint manipulator of thesis section 3.2 (examples/two_link) with a third link
# like the others at its tip, hinged: joint 1 a pin at the base, joints 2 and 3 free revolute
# hinges; the joint variables q2 and q3 (link 3 drawn in q3's frame, q3's origin at the end of
# link 2 in q2's frame). Three rigid-body modes. 16 Hermite elements per link (a small model for
# schedules over two variables: tests/schedule/test_schedule_grid.cpp, `quell schedule --poses
# q2=… --poses q3=…`).
dimension: 2d
mechanisms: 3
materials:
  steel: {E: 2.0e11, rho: 7850, nu: 0.3}
sections:
  bar: {shape: rectangle, width: 0.01, height: 0.01}
joint_variables:
  q2: {type: revolute, origin: [1, 0], range: [-180deg, 180deg], joint: hinge2}
  q3: {type: revolute, parent: q2, origin: [1, 0], range: [-180deg, 180deg], joint: hinge3}
nodes:
  joint1: [0, 0]
  joint2: [1, 0]
  joint3: {frame: q2, at: [1, 0]}
  tip: {frame: q3, at: [1, 0]}
links:
  link1: {from: joint1, to: joint2, material: steel, section: bar, elements: 16}
  link2: {from: joint2, to: joint3, material: steel, section: bar, elements: 16}
  link3: {from: joint3, to: tip, material: steel, section: bar, elements: 16}
joints:
  hinge2: {type: revolute, node: joint2, stiffness: 0, damping: 0}
  hinge3: {type: revolute, node: joint3, stiffness: 0, damping: 0}
supports:
  joint1: pinned
