// Transmission zeros (MATLAB zero): SLICOT AB08ND through quell::invariant_zeros; of a
// descriptor model SLICOT AG08BD through quell::descriptor_zeros.
#include "quell/analysis/zero.hpp"

#include "quell/linalg/invariant_zeros.hpp"

namespace quell {

ComplexVector zero(const StateSpace& sys) {
  return invariant_zeros(sys.A(), sys.B(), sys.C(), sys.D(), "zero");
}

DescriptorZeros zero(const DescriptorSystem& sys) {
  return descriptor_zeros(sys.E(), sys.A(), sys.B(), sys.C(), sys.D(), "zero");
}

}  // namespace quell
