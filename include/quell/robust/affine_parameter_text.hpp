// An uncertain mass or stiffness parameter written as text, the value of `--param` of quell
// robstab and quell wcgain (docs/cli.md): the lumped mass and the spring of uncertain_model.hpp
// (Zhou, Doyle & Glover 1996, §10.2) with their range and DOFs.
//
//   const quell::AffineParameter k2 = quell::parse_affine_parameter("spring,k2,80,60,100,1,-1", 2);
#pragma once

#include <string_view>

#include "quell/robust/uncertain_model.hpp"

namespace quell {

// "spring,NAME,NOMINAL,LOWER,UPPER,A,B" (a spring between DOFs A and B, 0-based, B = −1 for
// ground) or "mass,NAME,NOMINAL,LOWER,UPPER,DOF[,DOF...]" (a lumped mass on those DOFs), for a
// model of n DOFs. Throws InvalidArgument "--param 'TEXT': ..." naming what is wrong (the kind,
// a field that is not a number, the number of DOFs; what uncertain_range, spring and lumped_mass
// throw for the range and the DOFs).
AffineParameter parse_affine_parameter(std::string_view text, Eigen::Index n);

}  // namespace quell
