# The 2L2JM of examples/two_link/structure.yaml (thesis section 3.2, Table 3.1: two 1 m links,
# 10 x 10 mm, steel) as it stands on the shaker for the lab test of thesis chapter 5: joint 1
# clamped to the shaker table and joint 2 held by its motor, modelled as a rotational spring of
# 200 N·m/rad (an assumption: the thesis gives no holding stiffness). The "true" arm of the
# simulated test: E 3 % above the nominal 2.0e11 Pa and a 15 g tip mass (the accelerometer).
dimension: 2d
mechanisms: 0
materials:
  steel: {E: 2.06e11, rho: 7850, nu: 0.3}
sections:
  bar: {shape: rectangle, width: 0.01, height: 0.01}
nodes:
  joint1: [0, 0]
  joint2: [1, 0]
  tip: [2, 0]
links:
  link1: {from: joint1, to: joint2, material: steel, section: bar, elements: 42}
  link2: {from: joint2, to: tip, material: steel, section: bar, elements: 42}
joints:
  hinge2: {type: revolute, node: joint2, stiffness: 200, damping: 0}
supports:
  joint1: fixed
masses:
  - {at: joint2, mass: 0, inertia: 0}
  - {at: tip, mass: 0.015, inertia: 0}
