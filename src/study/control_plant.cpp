// The plant a study's controller sees: the measured output (optionally relative to another DOF:
// the modal state space of both, differenced) and the extra outputs, with the modes no output
// sees truncated exactly (a modal A is block diagonal; Zhou, Doyle & Glover 1996, §7.1: a
// truncated uncontrollable/unobservable block leaves the transfer function unchanged).
#include "quell/study/control_plant.hpp"

#include <algorithm>

#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/reduction/modred.hpp"

namespace quell::study {
namespace {

using Index = Eigen::Index;

const OutputSpec& output_spec(const PlantSpecs& specs, const std::string& name) {
  for (const OutputSpec& out : specs.outputs)
    if (out.name == name) return out;
  throw InvalidArgument(fmt::format("controller.output: no output '{}'", name));
}

}  // namespace

std::vector<OutputSpec> measured_output_specs(const PlantSpecs& specs,
                                              const std::vector<std::string>& names) {
  std::vector<OutputSpec> found;
  for (const std::string& name : names) {
    const auto it = std::find_if(specs.outputs.begin(), specs.outputs.end(),
                                 [&](const OutputSpec& out) { return out.name == name; });
    require(it != specs.outputs.end(), "controller.measured: no output '{}'", name);
    found.push_back(*it);
  }
  return found;
}

StateSpace without_unseen_modes(const StateSpace& sys, Index modes) {
  std::vector<Index> unseen;
  for (Index k = 0; k < modes; ++k)
    if (sys.C().col(2 * k).isZero(0.0) && sys.C().col(2 * k + 1).isZero(0.0))
      unseen.insert(unseen.end(), {2 * k, 2 * k + 1});
  return unseen.empty() ? sys : modred(sys, unseen, ModredMethod::truncate);
}

std::vector<OutputSpec> performance_output_specs(const PlantSpecs& specs, const std::string& output,
                                                 const std::string& relative_to) {
  const OutputSpec& out = output_spec(specs, output);
  std::vector<OutputSpec> outputs{out};
  if (!relative_to.empty()) {
    OutputSpec base = out;
    base.name = out.name + "_base";
    base.dof = relative_to;
    outputs.push_back(base);
  }
  return outputs;
}

StateSpace control_plant(const ModelSpec& model, const ModalModel& modes, const PlantSpecs& specs,
                         const StateSpace& full, const std::string& output,
                         const std::string& relative_to, const std::vector<OutputSpec>& extra) {
  if (relative_to.empty() && extra.empty()) {
    std::vector<Index> inputs(std::size_t(full.nu()));
    for (Index i = 0; i < full.nu(); ++i) inputs[std::size_t(i)] = i;
    return subsystem(full, {full.output_index(output)}, inputs)
        .with_input_groups(full.input_groups());
  }
  std::vector<OutputSpec> outputs = performance_output_specs(specs, output, relative_to);
  const OutputSpec out = outputs.front();
  const bool relative = !relative_to.empty();
  outputs.insert(outputs.end(), extra.begin(), extra.end());
  const StateSpace all = modal_state_space(modes, specs.inputs, outputs, modal_damping(model)).sys;
  // [output − base; extra] (or [output; extra]).
  const Index n = Index(extra.size());
  Matrix combine = Matrix::Zero(1 + n, all.ny());
  combine(0, 0) = 1.0;
  if (relative) combine(0, 1) = -1.0;
  combine.bottomRightCorner(n, n).setIdentity();
  std::vector<std::string> names{relative ? out.name + "_rel" : out.name};
  for (const OutputSpec& e : extra) names.push_back(e.name);
  return without_unseen_modes(series(all, StateSpace::gain(combine)), modes.modes())
      .with_output_names(names)
      .with_input_groups(all.input_groups());
}

}  // namespace quell::study
