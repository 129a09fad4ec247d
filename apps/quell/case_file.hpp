// The case file of `quell run` (docs/case-file.md): one YAML file that describes a study from the
// model to the report. Relative paths resolve against the case file's directory; every field has
// a documented default; unknown fields are errors naming file, line, column and the nearest
// valid name.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plant_source.hpp"
#include "quell/reduction/reduce.hpp"

namespace quell::cli {

struct SineComponent {
  double amplitude = 0.0;
  double frequency_hz = 0.0;
  double phase = 0.0;  // rad
};

// The excitation of the comparison and closed-loop runs: a sum of sines at one plant input.
struct Excitation {
  std::string input;  // the plant input it drives (a name of model.inputs)
  double dt = 0.0;    // s, sample step of the input and of every simulation
  double duration = 0.0;
  std::vector<SineComponent> sines;
};

struct ReductionCase {
  ReductionMethod method = ReductionMethod::match_dc;
  std::optional<Eigen::Index> order;
  std::optional<double> tol;
  RigidSelection rigid;
  std::optional<Eigen::Index> truncated_order;  // also the modal "Truncated" model (thesis 3.9)
};

// LQG output feedback (only the plant outputs are measured), designed on the reduced model when
// there is one, always verified on the full model.
struct ControllerCase {
  std::string control_input;  // the plant input the controller drives
  double q_output = 1.0;      // output weight Qy (every output)
  double r = 1.0;             // control weight R
  double qn = 1.0;            // process noise on the control input
  double rn = 1e-10;          // measurement noise
};

struct Case {
  std::string file;  // the case file, as given
  std::string title;
  PlantSource model;  // model.source resolved against the case file
  std::optional<ReductionCase> reduction;
  std::optional<Excitation> excitation;
  double newmark_gamma = 0.005;  // the reference transient (ANSYS TINTP)
  bool reference = true;         // run the Newmark reference when there is an excitation
  std::optional<ControllerCase> controller;
};

// Reads and checks a case file; FileError "FILE:LINE:COLUMN: FIELD: message" on any problem
// (including a referenced file that does not exist).
Case read_case(const std::string& path);

}  // namespace quell::cli
