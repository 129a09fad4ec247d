# The 2L2JM of structure.yaml (thesis section 3.2, Table 3.1) with the parameters model updating
# fits (README: Model updating): a lumped mass and rotary inertia at the hinge (joint 2: the
# bearing and its housing, which the thesis's FE models leave out) and at the tip, both 0 here so
# that this file and structure.yaml are the same model before updating.
dimension: 2d
mechanisms: 2
materials:
  steel: {E: 2.0e11, rho: 7850, nu: 0.3}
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
  hinge2: {type: revolute, node: joint2, stiffness: 0, damping: 0}
supports:
  joint1: pinned
points:
  disturbance: link1@L/6
masses:
  - {at: joint2, mass: 0, inertia: 0}
  - {at: tip, mass: 0, inertia: 0}
