// A mixed-sensitivity weight written as text, the value of `--ws`, `--wu` and `--wt` of quell augw
// and quell mixsyn (docs/cli.md): a static gain (quell::weight_gain) or MATLAB's
// makeweight(dc, wc, hf) (quell::makeweight; Skogestad & Postlethwaite 2005, eq. 2.105). A weight
// given as a model file is the caller's to read.
//
//   const quell::StateSpace Ws = quell::parse_weight("--ws", "1000,10,0.1");  // |Ws(j10)| = 1
#pragma once

#include <string_view>

#include "quell/lti/state_space.hpp"

namespace quell {

// "g" (a static gain) or "dc,wc,hf" (makeweight with |W(0)| = dc, |W(j·wc)| = 1, |W(j∞)| = hf),
// decimal numbers with spaces allowed around them. `field` names the input in the messages.
// Throws InvalidArgument "FIELD: expected a gain or \"dc,wc,hf\" (makeweight), got 'TEXT'" for
// a value that is not a number, "FIELD: expected 1 value (a gain) or 3 (dc,wc,hf), got N in
// 'TEXT'", "FIELD: 'VALUE' is not finite", "FIELD 'TEXT': " and makeweight's message for gains
// that do not make a weight (dc and hf on the same side of 1, a negative gain, wc <= 0), and
// "FIELD: not UTF-8 text".
StateSpace parse_weight(std::string_view field, std::string_view text);

}  // namespace quell
