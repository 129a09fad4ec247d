// Classification of modes by where their kinetic energy goes (the thesis's Table 2.2 does it by
// eye): per element, the kinetic energy ½·u̇ᵀM u̇ of each local DOF family — axial, torsion,
// bending with deflection along local y, along local z — the bending shares split between
// "vertical" and "lateral" by the squared direction cosine of the deflection with `vertical`.
// A mode with more than half of its whole kinetic energy (lumped masses included) in the links of
// one `part` (a link's `part:`
// in the structure file, e.g. `ball_screw`) is of that part's kind: "ball screw vertical mode"
// and "ball screw lateral mode" of the thesis's Table 2.2 are both `ball_screw`. A structure
// with a `lateral_axis` (an arm moving in a vertical plane) classifies the other modes by that
// plane, as Table 2.2 does: `lateral` when more of the elements' energy goes along the axis than
// across it (each family's motion: axial along the element, bending along its deflection,
// torsion half along each transverse axis), `vertical` (in the plane) otherwise.
//
//   const auto classes = classify_modes(fe, modal_analysis(fe, {.modes = 10}));
//   classes[3].kind == ModeKind::torsional; classes[3].energy.torsional  // ≈ 1
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/modal/modal_analysis.hpp"

namespace quell {

enum class ModeKind { rigid, vertical, lateral, axial, torsional, part };

// A mode is of a part's kind when more than this fraction of its kinetic energy is in that part.
inline constexpr double kPartEnergyShare = 0.5;

// Fractions of a mode's kinetic energy in the elements (they sum to 1; lumped masses are not
// counted).
struct ModeEnergy {
  double vertical = 0.0;
  double lateral = 0.0;
  double axial = 0.0;
  double torsional = 0.0;
};

struct ModeClass {
  // rigid for ω = 0; part when more than kPartEnergyShare of the energy is in one part; otherwise
  // by the plane of motion (a structure with a lateral axis) or the largest fraction of `energy`
  ModeKind kind = ModeKind::rigid;
  ModeEnergy energy;
  std::string part;         // the part holding the largest share of the energy ("" for none)
  double part_share = 0.0;  // that share of the kinetic energy
};

// One class per mode of `solution` (which must come from `fe`: Z has fe.dofs.size() rows).
// `vertical` is the global direction called vertical (unit or not; default z). Throws
// InvalidArgument on mismatched sizes or a zero `vertical`.
std::vector<ModeClass> classify_modes(const fem::FeModel& fe, const ModalSolution& solution,
                                      const Eigen::Vector3d& vertical = Eigen::Vector3d::UnitZ());

// The direction called vertical: y for a plane structure (drawn in x–y), z in space.
Eigen::Vector3d vertical_axis(fem::Dimension dimension);

// "rigid", "vertical", "lateral", "axial", "torsional", "part".
std::string_view mode_kind_name(ModeKind kind);
// The kind of a classified mode as quell modal prints it: its part's name for ModeKind::part
// (`ball_screw`), mode_kind_name otherwise. A view into `c`.
std::string_view mode_kind_name(const ModeClass& c);

}  // namespace quell
