// Structure parameters: a typed address of one scalar of a Structure (a material's E, ρ or G, a
// section's A, Iy, Iz, J, κ, a joint's or spring's stiffness, a lumped mass or inertia) by the
// path a user writes, e.g. `materials.alu.E`, `sections.upper.Iz`, `joints.j2.stiffness`,
// `springs[3].stiffness`, `masses.tip.mass` — the parameters of FE model updating (Friswell and
// Mottershead, "Finite Element Model Updating in Structural Dynamics", 1995, ch. 7: the
// physical parameters whose stiffness and mass matrices the sensitivity method adjusts).
//
//   Structure s = read_structure("examples/two_link/structure.yaml");
//   const StructureParameter E = parse_structure_parameter(s, "materials.steel.E");
//   set_parameter_value(s, E, 1.05 * parameter_value(s, E));
//   assemble(s);   // the model with the new modulus
//
// K and M are affine in every parameter (K = K₀ + p·K₁) for Euler–Bernoulli elements, masses,
// springs and joint springs; a Timoshenko link's shear parameter Φ = 12EI/(κGAL²) makes its
// matrices nonlinear in its material's and section's parameters (see `is_affine`).
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "quell/fem/structure.hpp"

namespace quell::fem {

enum class ParameterField {
  E,                    // materials.NAME.E [Pa]
  rho,                  // materials.NAME.rho [kg/m³]
  G,                    // materials.NAME.G [Pa] (independent of E once read: fitting E keeps G)
  A,                    // sections.NAME.A [m²]
  Iy,                   // sections.NAME.Iy (or .I in 2d) [m⁴]
  Iz,                   // sections.NAME.Iz [m⁴]
  J,                    // sections.NAME.J [m⁴]
  kappa_y,              // sections.NAME.kappa_y
  kappa_z,              // sections.NAME.kappa_z
  joint_stiffness,      // joints.NAME.stiffness [N·m/rad]
  spring_stiffness,     // springs[i].stiffness [N/m or N·m/rad]
  mass,                 // masses[i].mass or masses.POINT.mass [kg]
  inertia_x,            // masses[i].inertia_x [kg·m²] (3d)
  inertia_y,            // masses[i].inertia_y [kg·m²] (3d)
  inertia_z,            // masses[i].inertia_z, in 2d also masses[i].inertia [kg·m²]
  bearing_translation,  // joints.NAME.translation of a prismatic joint [N/m]
  bearing_rotation,     // joints.NAME.rotation [N·m/rad]
  bearing_torsion,      // joints.NAME.torsion [N·m/rad]
  drive_stiffness,      // joints.NAME.drive [N/m]
};

struct StructureParameter {
  // The canonical path: materials.NAME.FIELD, sections.NAME.FIELD (Iy for I),
  // joints.NAME.stiffness, springs[i].stiffness, masses[i].FIELD (a point resolved to the index).
  std::string path;
  ParameterField field = ParameterField::E;
  // into Structure::materials, sections, joints (prismatic_joints for the bearing and drive
  // fields), springs or masses
  int index = -1;
};

// Parses a parameter path. Lists are indexed from 0 in file order (`springs[0]` is the first
// spring); `masses.POINT.FIELD` is the one lumped mass at POINT (a node, joint, point name or
// link station, as parse_point). Throws InvalidArgument "parameter 'PATH': ..." for an unknown
// kind (naming materials, sections, joints, springs, masses), an unknown name (the nearest valid
// one), an unknown field (the valid ones of that kind), an index outside the list (its size),
// no or several masses at POINT, a rigid joint's stiffness (nothing to fit), or a 3d `inertia`.
StructureParameter parse_structure_parameter(const Structure& s, std::string_view path);

// The parameter's value in s. Throws InvalidArgument when p.index is outside s's list.
double parameter_value(const Structure& s, const StructureParameter& p);
// Sets it. Throws InvalidArgument "parameter 'PATH': must be > 0, got V" unless the value is
// finite and admissible: > 0 for material, section and spring parameters, ≥ 0 for masses,
// inertias and joint stiffnesses (a joint's 0 is a free hinge: a mechanism).
void set_parameter_value(Structure& s, const StructureParameter& p, double value);

// True when the value 0 is admissible (masses, inertias, joint stiffnesses).
bool may_be_zero(ParameterField field);
// True when K and M of s are affine in p: false only for a material or section parameter used by
// a Timoshenko link.
bool is_affine(const Structure& s, const StructureParameter& p);

// The structure file's text with the values of `parameters` taken from s (the fitted structure
// read from `text`): a fitted material is written with E, rho, nu and G explicit (so that G does
// not follow a fitted E on reading), a fitted section in direct form (A, Iy, Iz, J, kappa_y,
// kappa_z), joints', springs' and masses' entries in place; everything else as yaml-cpp reads
// and emits it (comments are not kept). Reading the result gives s's values exactly (shortest
// round-trip decimal). Throws FileError (file:line:column) if `text` is not the file s was read
// from (an entry missing).
std::string structure_text_with_values(std::string_view text, const Structure& s,
                                       std::span<const StructureParameter> parameters);

}  // namespace quell::fem
