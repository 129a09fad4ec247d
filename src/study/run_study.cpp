// A study end to end (docs/case-file.md): the stages of quell/study in the order of the thesis —
// model (chapter 3.2–3.4), the identification of measured records against it (chapter 5,
// section 1.6), reduction (3.5–3.9), comparison with the Newmark reference (eq.
// 3-47), controller verified on the full model (4.4–4.5), vibration evaluation (2.2), the sampled
// loop with the hardware (chapter 5).
#include "quell/study/run_study.hpp"

#include <fmt/format.h>

#include "quell/base/error.hpp"
#include "quell/study/disturbance_series.hpp"

namespace quell::study {
namespace {

// Announces the stages one by one and remembers the current one for failure messages.
class StageCounter {
 public:
  StageCounter(const Progress& progress, int count) : progress_(progress), count_(count) {}
  void start(std::string name) {
    current_ = std::move(name);
    if (progress_) progress_({.index = ++done_, .count = count_, .name = current_});
  }
  const std::string& current() const { return current_; }

 private:
  const Progress& progress_;
  int count_;
  int done_ = 0;
  std::string current_;
};

StudyResult run_stages(const StudySpec& spec, StageCounter& stages) {
  stages.start("model and modal state space");
  StudyResult r{.spec = spec, .model = model_stage(spec.model)};
  const StateSpace& full = r.model.full.sys;
  if (spec.identify) {
    stages.start("identification of the measured records");
    r.identification = identify_stage(*spec.identify, r.model, spec.model);
  }
  std::vector<NamedModel> models{{"full", full}};
  if (spec.reduction) {
    stages.start("model reduction");
    r.reduction = reduction_stage(*spec.reduction, full);
    models.push_back({"reduced", r.reduction->reduced.sys});
    if (r.reduction->truncated) models.push_back({"truncated", r.reduction->truncated->sys});
  }
  std::optional<TimeSeries> excitation;
  if (spec.excitation) {
    stages.start(spec.reference ? "comparison with the Newmark reference" : "simulation");
    r.comparison = comparison_stage(spec, r.model, models);
    excitation = r.comparison->excitation;
  }
  if (!spec.controller) return r;
  stages.start("controller design and verification on the full model");
  const TimeSeries d = loop_disturbance(spec, excitation);
  r.controller =
      controller_stage(spec, r.model, d, evaluation_frequencies(spec.vibration, r.model.modes));
  stages.start("vibration evaluation (transmissibility, PSD)");
  r.vibration = vibration_stage(*r.controller,
                                disturbance_info(spec.disturbance, r.model.specs,
                                                 r.controller->input, spec.controller->output),
                                spec.vibration);
  if (spec.hardware) {
    stages.start("sampled loop with the actuators, sensor and delay");
    r.hardware = hardware_stage(spec, r.model, *r.controller);
  }
  if (spec.uncertainty) {
    stages.start("robust stability over the uncertain parameters (mu, Monte Carlo)");
    r.robust =
        robust_stage(*spec.uncertainty, spec.model, r.model, *spec.controller, *r.controller);
    for (const UncertainPose& pose : spec.uncertainty->poses) {
      stages.start(fmt::format("robust stability at {} (model array over the pose)", pose.label));
      r.robust_poses.push_back(
          robust_at_pose(*spec.uncertainty, pose, spec.model, *spec.controller, *r.controller));
    }
  }
  return r;
}

}  // namespace

int stage_count(const StudySpec& spec) {
  return 1 + int(spec.reduction.has_value()) + int(spec.excitation.has_value()) +
         2 * int(spec.controller.has_value()) + int(spec.hardware.has_value()) +
         int(spec.identify.has_value()) + int(spec.uncertainty.has_value()) +
         (spec.uncertainty ? int(spec.uncertainty->poses.size()) : 0);
}

StudyResult run_study(const StudySpec& spec, const Progress& progress) {
  StageCounter stages(progress, stage_count(spec));
  try {
    return run_stages(spec, stages);
  } catch (const Error& e) {
    throw FileError(fmt::format("{}: {}: {}", spec.file, stages.current(), e.what()));
  }
}

}  // namespace quell::study
