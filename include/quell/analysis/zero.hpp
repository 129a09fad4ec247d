// Transmission zeros of a state-space model (MATLAB/Octave zero, tzero), by SLICOT AB08ND, and of
// a descriptor model with its infinite and Kronecker structure, by SLICOT AG08BD.
#pragma once

#include "quell/linalg/descriptor_zeros.hpp"
#include "quell/lti/descriptor_system.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

// The invariant zeros of (A, B, C, D) (quell::invariant_zeros): for a minimal realization the
// transmission zeros, the values of s (z) where G loses its normal rank; for a SISO model the
// roots of the numerator of G. Any number of inputs and outputs; empty for a static gain or when
// G has no finite zero. Throws NumericalError if QZ does not converge.
ComplexVector zero(const StateSpace& sys);

// The zeros of a descriptor model (quell::descriptor_zeros): `finite` are the λ where
// [A − λE, B; C, D] loses its normal rank, equal to zero(explicit_state_space(sys)) when E is
// invertible; E singular is allowed. Throws NumericalError if QZ does not converge.
DescriptorZeros zero(const DescriptorSystem& sys);

}  // namespace quell
