# The 2L2JM of structure_update.yaml with Timoshenko links (shear deformation and rotary inertia,
# as ANSYS BEAM188 models them): the comparison model of README, Model updating.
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
  link1: {from: joint1, to: joint2, material: steel, section: bar, elements: 42, theory: timoshenko}
  link2: {from: joint2, to: tip, material: steel, section: bar, elements: 42, theory: timoshenko}
joints:
  hinge2: {type: revolute, node: joint2, stiffness: 0, damping: 0}
supports:
  joint1: pinned
points:
  disturbance: link1@L/6
masses:
  - {at: joint2, mass: 0, inertia: 0}
  - {at: tip, mass: 0, inertia: 0}
