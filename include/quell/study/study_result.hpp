// The typed result of a study (quell::study::run_study): the specification it ran and each
// stage's result; a stage the case does not ask for is empty. quell/report writes the report,
// results.json, the models and the series from it.
#pragma once

#include <optional>
#include <vector>

#include "quell/study/comparison_stage.hpp"
#include "quell/study/controller_stage.hpp"
#include "quell/study/hardware_stage.hpp"
#include "quell/study/identify_stage.hpp"
#include "quell/study/model_stage.hpp"
#include "quell/study/reduction_stage.hpp"
#include "quell/study/robust_stage.hpp"
#include "quell/study/study_spec.hpp"
#include "quell/study/vibration_stage.hpp"

namespace quell::study {

struct StudyResult {
  StudySpec spec;
  StudyModel model;
  std::optional<StudyReduction> reduction;            // spec.reduction
  std::optional<StudyComparison> comparison;          // spec.excitation
  std::optional<StudyController> controller;          // spec.controller
  std::optional<StudyVibration> vibration;            // spec.controller
  std::optional<StudyHardware> hardware;              // spec.hardware
  std::optional<StudyIdentification> identification;  // spec.identify
  std::optional<StudyRobust> robust;                  // spec.uncertainty
  std::vector<RobustAtPose> robust_poses;             // spec.uncertainty->poses, in order
};

}  // namespace quell::study
