// A structure text with a parameter of every kind (fem/structure_parameter.hpp), for the tests
// of structure parameters, sensitivities and model updating.
#pragma once

namespace quell::testing {

// A plane frame: two links (steel below, aluminium above, a rectangle and a direct section)
// joined by a torsional spring at the knee; a spring holds the tip, lumped masses sit on the tip
// and on the lower link. No mechanism; its flexible modes are simple (distinct).
inline constexpr const char* kParameterFrame = R"(
materials:
  steel: {E: 2.0e11, rho: 7850}
  alu: {E: 7.0e10, rho: 2700, nu: 0.33}
sections:
  bar: {shape: rectangle, width: 0.01, height: 0.02}
  upper: {A: 1.0e-4, I: 2.0e-9}
nodes: {base: [0, 0], knee: [1, 0], tip: [1.6, 0.8]}
links:
  lower: {from: base, to: knee, material: steel, section: bar, elements: 8}
  upper: {from: knee, to: tip, material: alu, section: upper, elements: 8}
joints:
  j2: {type: revolute, node: knee, stiffness: 150}
supports: {base: fixed}
springs:
  - {dof: tip:uy, stiffness: 400}
masses:
  - {at: tip, mass: 0.5, inertia: 0.002}
  - {at: lower@L/2, mass: 0.25}
)";

}  // namespace quell::testing
