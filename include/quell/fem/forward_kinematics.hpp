// Forward kinematics of a structure's joint variables: the frame of each variable at a pose by
// the composition of homogeneous transformations along the chain (Siciliano et al., "Robotics:
// Modelling, Planning and Control", Springer 2009, §2.7 and §2.8; the origin-and-axis joint
// description of URDF instead of Denavit–Hartenberg parameters), and the structure placed there.
//
//   T_i(q) = T_parent(i) · Trans(origin_i) · Rot(axis_i, q_i)     (revolute)
//   T_i(q) = T_parent(i) · Trans(origin_i + q_i · axis_i)          (prismatic)
//
// A node given in frame i sits at T_i(q) · local; a link's `up` turns with its `to` node's frame;
// a revolute variable's hinge gets the axis R_parent(i) · axis_i; a `lateral_axis` written in
// frame i turns to R_i(q) · axis. Everything else (materials,
// sections, meshes, supports, masses, springs, stations as fractions of the links) is unchanged:
// lumped rotary inertias stay about the global axes, supports fix global components.
//
//   const Structure s = read_structure("arm.yaml");
//   const FeModel fe = assemble(structure_at_pose(s, parse_pose(s, "q2=30deg")));
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"

namespace quell::fem {

// The frame of every joint variable (index as Structure::joint_variables) in global axes at
// `pose` (variables it omits at the structure's values). Throws InvalidArgument as check_pose.
std::vector<Eigen::Isometry3d> joint_frames(const Structure& structure, const Pose& pose);

// `structure` with its nodes, links' up vectors and hinge axes placed at `pose` and its
// variables' values set to the pose (pure: no I/O). Throws InvalidArgument as check_pose, and
// naming the link and the pose when the pose makes a link's length zero or its `up` parallel
// to it.
Structure structure_at_pose(const Structure& structure, const Pose& pose);

}  // namespace quell::fem
