// Physical values of a perturbation Δ of an uncertain model (Zhou, Doyle & Glover 1996, §10.2,
// the real parameters; Skogestad & Postlethwaite 2005, §7.4, a delay's cover): the parameters'
// δᵢ scaled back to their ranges, each delay channel's Δⱼ read as the delay equivalent to it at
// the frequency where Δ acts.
#include "robust/destabilizing_values.hpp"

namespace quell::robust_detail {

DestabilizingValues destabilizing_values(const UncertainModel& model, const ComplexMatrix& Delta,
                                         double frequency) {
  DestabilizingValues out;
  Eigen::Index at = 0;
  for (std::size_t i = 0; i < model.parameters.size(); ++i) {
    out.values.push_back(model.parameters[i].value(Delta(at, at).real()));
    at += model.repetitions[i];
  }
  out.delay_Delta.resize(model.delay_channels());
  Eigen::Index j = 0;
  for (const LoopDelay& d : model.delays)
    for (std::size_t k = 0; k < d.inputs.size(); ++k, ++at, ++j) {
      out.delay_Delta(j) = Delta(at, at);
      out.values.push_back(equivalent_delay(d.max_delay, frequency, Delta(at, at)));
    }
  return out;
}

}  // namespace quell::robust_detail
