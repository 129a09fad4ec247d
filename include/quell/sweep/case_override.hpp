// Numeric fields of a case file (docs/case-file.md) replaced in its YAML text, before the case
// reader sees it (docs/sweep.md): so every value a sweep sets is checked by the reader with its
// usual message, at the line and column of the field in the file (the text is changed only
// inside the field's scalar). A field is named by its dotted path: map keys joined by '.', list
// entries by [index] from 0 ("model.zeta", "controller.weights.effort.dc",
// "excitation.sines[1][0]").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace quell::sweep {

// The dotted paths of every numeric scalar of the YAML `text` (a plain scalar that reads whole
// as a finite number), in document order. Throws FileError "SOURCE: ..." for text that is not
// YAML.
std::vector<std::string> numeric_fields(std::string_view text, std::string_view source);

// `text` with the scalar at each of `paths` replaced by the shortest decimal form that reads
// back as the same double (std::to_chars); `values` has one entry per path. Throws
// InvalidArgument for a path that is malformed, that the text does not have ("SOURCE has no
// field P" with the nearest numeric field), that is a map or a list, or whose scalar is not a
// number ("P is 'text', not a number"); FileError for text that is not YAML.
std::string override_fields(std::string_view text, std::string_view source,
                            const std::vector<std::string>& paths,
                            const std::vector<double>& values);

}  // namespace quell::sweep
