// An uncertain mass, stiffness or actuator gain written as text, the value of `--param` of quell
// robstab and quell wcgain (docs/cli.md): the lumped mass, the spring and the actuator gain of
// uncertain_model.hpp
// (Zhou, Doyle & Glover 1996, §10.2) with their range and DOFs.
//
//   const quell::AffineParameter k2 = quell::parse_affine_parameter("spring,k2,80,60,100,1,-1", 2);
#pragma once

#include <string_view>

#include "quell/robust/uncertain_model.hpp"

namespace quell {

// "spring,NAME,NOMINAL,LOWER,UPPER,A,B" (a spring between DOFs A and B, 0-based, B = −1 for
// ground), "mass,NAME,NOMINAL,LOWER,UPPER,DOF[,DOF...]" (a lumped mass on those DOFs) or
// "gain,NAME,NOMINAL,LOWER,UPPER,INPUT" (the actuator gain of plant input INPUT, 0-based,
// relative to the model's), for a model of n DOFs. Throws InvalidArgument "--param 'TEXT': ..."
// naming what is wrong (the kind, a field that is not a number, the number of DOFs; what
// uncertain_range, spring and lumped_mass throw for the range and the DOFs).
AffineParameter parse_affine_parameter(std::string_view text, Eigen::Index n);

}  // namespace quell
