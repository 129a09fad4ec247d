// The targets of FE model updating (Friswell and Mottershead, "Finite Element Model Updating in
// Structural Dynamics", 1995, ch. 7): measured natural frequencies, their weights, and how each
// is paired with a computed mode — by order, by mode number, by kind (thesis Table 2.2 labels
// its modes lateral / vertical), or by the MAC of a measured mode row at named DOFs
// (modal_assurance.hpp). The file format is docs/update-targets.md.
//
//   const UpdateTargets t = read_update_targets("targets.yaml");
//   t.targets[0].frequency   // Hz
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/modal/mode_classification.hpp"

namespace quell {

enum class TargetPairing {
  order,  // the i-th target ↔ the i-th flexible mode (rigid-body modes skipped)
  mode,   // each target names its mode: `mode` (1-based, rigid modes counted, as `quell modal`)
  kind,   // the j-th target of a kind ↔ the j-th flexible mode of that kind (classify_modes)
  mac,    // the assignment of largest total MAC between target and computed mode rows
};

struct FrequencyTarget {
  double frequency = 0.0;              // [Hz], > 0
  double weight = 1.0;                 // of its residual, > 0
  int mode = 0;                        // pairing mode: 1-based mode number
  ModeKind kind = ModeKind::vertical;  // pairing kind (not rigid)
  std::string part;                    // pairing kind, kind part: the part's name (`ball_screw`)
  Vector shape;                        // pairing mac: the mode row at UpdateTargets::dofs
};

struct UpdateTargets {
  std::vector<FrequencyTarget> targets;  // non-empty
  TargetPairing pairing = TargetPairing::order;
  std::vector<std::string> dofs;  // pairing mac: DOF addresses of the shapes (fem::DofMap)
  double mac_threshold = 0.5;     // pairing mac: a pair below it is no pair (an error)
};

// Reads a targets file (docs/update-targets.md). Throws FileError "FILE:LINE:COLUMN: FIELD: ..."
// for a syntax error, an unknown key, a missing or non-positive frequency or weight, a pairing
// other than order/mode/kind/mac, a target without the entry its pairing needs (mode, kind,
// shape), a shape whose length differs from `dofs`, an all-zero shape, or no targets.
UpdateTargets read_update_targets(const std::filesystem::path& file);

// A target's kind as classify_modes names a mode's (mode_kind_name): its part for ModeKind::part.
std::string_view target_kind_name(const FrequencyTarget& target);
// The same from text; `file` names the source in messages.
UpdateTargets parse_update_targets(std::string_view text, std::string_view file = "<string>");

}  // namespace quell
