// The physical values of a destabilizing perturbation of an uncertain model, private to the
// robust module (robstab and wcgain): each real parameter at pᵢ = cᵢ + δᵢhᵢ (Zhou, Doyle & Glover
// 1996, §10.2), each delay channel's complex Δⱼ mapped to its equivalent delay (equivalent_delay).
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell::robust_detail {

struct DestabilizingValues {
  std::vector<double> values;  // value_names(model): the parameters, then the delays (s)
  ComplexVector delay_Delta;   // per delay channel, its entry of Delta
};

// Delta (perturbation_size() square, block diagonal in the model's structure) at `frequency`
// (rad/s): real parameters from the real part of their first diagonal entry, delays from their
// complex entry.
DestabilizingValues destabilizing_values(const UncertainModel& model, const ComplexMatrix& Delta,
                                         double frequency);

}  // namespace quell::robust_detail
