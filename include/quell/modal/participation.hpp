// Modal participation factors for base excitation (Chopra, Dynamics of Structures, 4th ed.,
// sections 13.1-13.2): a structure whose supports move together with acceleration a_b(t) in
// direction d, written in the motion q relative to the base, feels the inertial load −M r_d a_b,
// r_d the rigid unit translation of every node in d. In modal coordinates (ZᵀMZ = I) the load of
// mode k is −Γ_dk a_b with Γ_d = Zᵀ M r_d.
//
// M r_d is taken over the unconstrained mass matrix (free rows, every column): with consistent
// element mass the support DOFs, which move with the base, couple into their neighbours
// (M_fs·1). fe.M (free × free) alone would miss that share and give a static base response off
// by the mass of the elements at the supports (3.6e-6 relative for the 42-element cantilever).
//
//   const FeModel fe = fem::assemble(fem::read_structure("examples/cantilever/structure.yaml"));
//   const ModalSolution s = modal_analysis(fe, {.modes = 20});
//   const ModalModel m = with_participation(modal_model(s, fe.dofs, {"tip:uy"}), fe, s);
//   m.participation("uy")  // Γ_uy of the 20 modes
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_model.hpp"

namespace quell {

// The translation directions (ux, uy, uz; in a plane ux, uy) that at least one support fixes:
// the directions in which the base can drive the structure.
std::vector<fem::Component> base_directions(const fem::FeModel& fe);

// r_d over the free DOFs of `fe` (n): 1 at the `d` translation of every mesh node, 0 at every
// rotation (node and hinge rotations) and other translation, taken from the raw DOF layout.
// Throws InvalidArgument if `direction` is not a translation the structure's nodes carry.
Eigen::VectorXd rigid_translation(const fem::FeModel& fe, fem::Component direction);

// The inertial load of a unit base acceleration in `direction` over the free DOFs: rows of the
// unconstrained M times the rigid translation (free and support DOFs), i.e. fe.M·r_d plus the
// element mass coupling of the supports. Throws as rigid_translation.
Eigen::VectorXd base_inertia_load(const fem::FeModel& fe, fem::Component direction);

// Γ_d = Zᵀ M r_d = Zᵀ base_inertia_load(fe, d) (1 × modes) of `solution` (a modal analysis of `fe`)
// for every direction of base_directions(fe), keyed "ux", "uy", "uz". Throws InvalidArgument if Z
// has not n rows.
std::map<std::string, Eigen::RowVectorXd> participation_factors(const fem::FeModel& fe,
                                                                const ModalSolution& solution);

// `model` (the rows of `solution` at some DOFs of `fe`) with participation_factors(fe, solution)
// attached. Throws InvalidArgument if the model and the solution differ in their modes.
ModalModel with_participation(ModalModel model, const fem::FeModel& fe,
                              const ModalSolution& solution);

}  // namespace quell
