// Modal state-space plants of a structure at a sequence of poses on one consistent modal basis,
// the realization in which a gain-scheduled controller's matrices can be interpolated (docs/
// schedule.md): at each pose after the first, every flexible mode is paired with the previous
// pose's aligned mode of largest MAC (Kuhn's one-to-one assignment: quell/modal/
// modal_assurance.hpp, Allemang & Brown 1982) and its sign chosen so that the two shapes point
// the same way (φ_prevᵀφ > 0); the rigid-body modes, a subspace whose basis the eigensolver
// picks freely, are rotated onto the previous pose's by the orthogonal Procrustes solution
// Q = U Vᵀ of R_curᵀ R_prev = U Σ Vᵀ (Schönemann, Psychometrika 31(1), 1966). So modal state j
// is the same shape family at every pose, with the same sign: without this, A(θ), B(θ), C(θ)
// and the gains would jump where the ascending order or an eigenvector's sign changes. On a
// rectangular grid of several variables (schedule_grid.hpp) each grid point is aligned with its
// neighbour one step back along its last variable not at its first value (a spanning tree: the
// line of the first variable, then the lines of the next from it, …), and every other pair of
// neighbours is checked to pair mode j with mode j with shapes pointing the same way, so the
// basis is one over the whole grid, not only along the tree's lines.
//
//   const auto plants = aligned_modal_plants(arm, fem::parse_pose_sweep(arm, "q2=0:30:90deg"),
//                                            inputs, outputs, ModalDamping::uniform(5e-5),
//                                            {.modes = 6});
//   plants[k].sys   // states [q1, q1_dot, …] of the first pose's modes, at pose k
#pragma once

#include <vector>

#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/modal/modal_damping.hpp"
#include "quell/modal/plant_spec.hpp"
#include "quell/schedule/schedule_grid.hpp"

namespace quell {

struct AlignedPlantOptions {
  Eigen::Index modes = 6;  // the lowest modes at the first pose (rigid included)
  // Candidates searched at each later pose: modes + extra_modes (as ModeTrackingOptions).
  Eigen::Index extra_modes = 4;
  double threshold = 0.5;  // a pairing below this MAC is an error (smaller steps)
};

struct AlignedModalPlant {
  fem::Pose pose;
  StateSpace sys;                // modal_state_space of the aligned modes (states q1, q1_dot, …)
  Eigen::VectorXd omega;         // the aligned modes' natural frequencies [rad/s]
  Eigen::Index rigid_modes = 0;  // the first rigid_modes modes are rigid-body modes
};

// The modal plants (modal_state_space: thesis eqs. 3-32 to 3-35, with `inputs`, `outputs` and
// `damping`) of `structure` at each of `poses` (structure_at_pose, assemble, modal_analysis), on
// the aligned basis above. The poses should be ordered along a path with steps small enough for
// the shapes to follow. Throws InvalidArgument for no poses, options out of range, a bad pose
// (check_pose), a pose with other DOFs or another rigid-mode count, a bad spec (as
// modal_state_space); NumericalError naming the mode and the two poses when a mode's best
// pairing is below the threshold.
std::vector<AlignedModalPlant> aligned_modal_plants(const fem::Structure& structure,
                                                    const std::vector<fem::Pose>& poses,
                                                    const std::vector<InputSpec>& inputs,
                                                    const std::vector<OutputSpec>& outputs,
                                                    const ModalDamping& damping,
                                                    const AlignedPlantOptions& options = {});

// The same at the points of `grid` (grid_point's numbering), each the pose `base` with the
// grid's variables (joint variables of `structure`) at the point's values. Throws as above, and
// NumericalError naming the mode and the two poses when two neighbours off the tree do not pair
// mode j with mode j (MAC below the threshold, another mode or the opposite sign): a finer grid.
std::vector<AlignedModalPlant> aligned_modal_plants(const fem::Structure& structure,
                                                    const ScheduleGrid& grid, const fem::Pose& base,
                                                    const std::vector<InputSpec>& inputs,
                                                    const std::vector<OutputSpec>& outputs,
                                                    const ModalDamping& damping,
                                                    const AlignedPlantOptions& options = {});

}  // namespace quell
