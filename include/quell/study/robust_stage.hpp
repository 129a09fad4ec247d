// The robust analysis stage of a study (docs/case-file.md `uncertainty:`): the case's model with
// its uncertain physical parameters as the exact LFT (quell::uncertain_second_order over the
// modal coordinates), closed with the study's controller; the robust stability margin with the
// destabilizing physical values checked by the poles (MATLAB robstab; Packard & Doyle 1993), μ
// over frequency, and the Monte-Carlo check over the ranges (MATLAB usample), a second oracle.
#pragma once

#include <optional>
#include <vector>

#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/study/controller_stage.hpp"
#include "quell/study/model_stage.hpp"
#include "quell/study/study_spec.hpp"

namespace quell::study {

struct StudyRobust {
  // Inputs [w; controls], outputs [z; measured outputs]: the plant `quell robstab PLANT
  // --controller K` takes (K uses every input and output of the plant u → y).
  UncertainModel plant;
  bool centre_stable = false;  // the loop with every parameter at its range's centre
  // robstab of the loop (u = −(−K) y: the study's K, u = K y); none when the centre is unstable.
  std::optional<PhysicalRobustStability> stability;
  MonteCarloResult monte_carlo;  // spec.samples plants in the ranges, seeded: stability alone
};

// Throws InvalidArgument naming the parameter for a mass at an output that is not a
// displacement, a mode the model does not have, a range that does not hold its nominal; as
// uncertain_second_order, robstab and monte_carlo.
StudyRobust robust_stage(const UncertaintySpec& spec, const ModelSpec& model_spec,
                         const StudyModel& model, const StudyController& controller);

}  // namespace quell::study
