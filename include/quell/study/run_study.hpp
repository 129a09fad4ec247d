// A whole study from its specification (docs/case-file.md): model → identification of measured
// records → reduction → comparison with
// the Newmark reference → controller designed on the reduced model and verified on the full one
// → vibration evaluation → sampled loop with the hardware, each stage when the case asks for it.
// No file is written; quell/report writes the report from the result.
//
//   const auto spec = quell::study::read_case_file("examples/cantilever/case.yaml");
//   const auto result = quell::study::run_study(spec, [](const quell::study::StageProgress& p) {
//     fmt::print("[{}/{}] {}\n", p.index, p.count, p.name);
//   });
#pragma once

#include <functional>
#include <string>

#include "quell/study/study_result.hpp"
#include "quell/study/study_spec.hpp"

namespace quell::study {

// A stage about to start: the index-th (1-based) of the count stages this spec runs.
struct StageProgress {
  int index = 0;
  int count = 0;
  std::string name;  // e.g. "model and modal state space"
};
using Progress = std::function<void(const StageProgress&)>;

// The number of stages run_study runs for `spec` (1 + one per optional stage, identify included;
// the controller counts two: design and vibration evaluation).
int stage_count(const StudySpec& spec);

// Runs the stages, calling `progress` (when set) before each. A failure inside a stage is
// rethrown as FileError "FILE: STAGE: message" (FILE the spec's file, STAGE the stage's name).
StudyResult run_study(const StudySpec& spec, const Progress& progress = {});

}  // namespace quell::study
