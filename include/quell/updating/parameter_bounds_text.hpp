// A structure parameter and its bounds written as text, the items of `--parameters` of
// quell update (docs/cli.md): PATH[LOWER:UPPER], PATH a structure parameter
// (structure_parameter.hpp), the bounds of the fit (Friswell and Mottershead 1995, ch. 7).
//
//   const quell::ParameterBounds b = quell::parse_parameter_bounds(s,
//   "materials.steel.E[1e11:3e11]");
#pragma once

#include <string_view>

#include "quell/fem/structure.hpp"
#include "quell/updating/model_updating.hpp"

namespace quell {

// `PATH[LOWER:UPPER]`; the bounds are the last bracket (springs[0].stiffness[100:500]). Throws
// InvalidArgument "--parameters: ..." for another shape or a bound that is not a number, and
// what parse_structure_parameter throws for the path (update_structure checks the bounds).
ParameterBounds parse_parameter_bounds(const fem::Structure& s, std::string_view item);

}  // namespace quell
