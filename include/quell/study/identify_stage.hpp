// The identification stage of a study (docs/case-file.md `identify:`): the measured records
// identified as `quell ident` does (N4SID or MOESP at an order or the automatic one) with the
// stabilization diagram as `quell modes` draws it — or a frequency response table fitted as
// `quell fitfrf` does (vf), or an impulse or free-decay record realized as `quell era` does —
// and the identified modes against the case model's at the sensor DOFs — frequencies, damping,
// MAC — with the frequency responses of the identified model, the case model and the
// measurement side by side.
#pragma once

#include <string>
#include <vector>

#include "quell/identification/modal_parameters.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/identification/stabilization_diagram.hpp"
#include "quell/study/model_stage.hpp"
#include "quell/study/study_spec.hpp"

namespace quell::study {

// An identified mode and the case model's mode nearest to it in frequency among the compared ones.
struct ModePairing {
  Eigen::Index identified = 0;   // into StudyIdentification::modes
  Eigen::Index model = 0;        // into StudyIdentification::model_modes
  double frequency_error = 0.0;  // (f_identified − f_model) / f_model
  double mac = 0.0;              // MAC of the two shapes at the sensors
};

// One input → output pair of the records and its magnitudes on StudyIdentification::f_hz.
struct FrequencyResponsePair {
  std::string input, output;  // the records' names (era, vf: "input" for their one input)
  Vector measured, identified;
  // The case model's, from its input of the record input's name (the first record input: the
  // spec's model_input, default the model's first input) to the output model_outputs names; NaN
  // when the case model has no such input.
  Vector model;
};

struct StudyIdentification {
  double Ts = 0.0;             // s, the records' sample time after the handling
  Eigen::Index samples = 0;    // over all experiments, after the handling
  IdentifiedModel identified;  // quell ident's model, singular values and order
  StabilizationDiagram
      diagram;  // quell modes's (era: quell era --orders) over the orders; vf: none
  std::vector<IdentifiedMode> modes;  // modal_parameters of the identified model
  // The case model's flexible modes below the records' Nyquist frequency that the sensors see:
  // their indices into the model's modes, frequencies (Hz), damping ratios and shapes at the
  // sensor DOFs (sensors × modes).
  std::vector<Eigen::Index> model_modes;
  Vector model_frequencies_hz, model_damping;
  Matrix model_shapes;
  Matrix mac;  // identified modes × compared model modes (modal_assurance of the shapes)
  std::vector<ModePairing> pairs;  // one per identified mode (none without model modes)
  // The frequency responses of every input → output pair, 0 < f < the Nyquist frequency (f_hz):
  // measured (n4sid, moesp: tfestimate's H1 of the input and output columns of the first
  // experiment on its grid; vf: the table; era: the DFT of the record on 256 frequencies),
  // identified model, case model; magnitudes.
  Vector f_hz;
  std::vector<FrequencyResponsePair> frf;  // the outputs of the first input, then of the next
};

// Reads the records (FileError naming one), reads their outputs back through the sensor chain
// when the spec names one (hardware::displacement_of_counts) and identifies them. Throws
// InvalidArgument as measured_experiments, n4sid and stabilization_diagram (a record too short
// for the order: "order N is larger than the data allow"), for counts the chain cannot have
// given ("RECORD: identify.sensor FILE: column 'y', sample K: ..."), and for a model_outputs
// entry or model_input that is not a signal of the case model.
StudyIdentification identify_stage(const IdentifySpec& spec, const StudyModel& model,
                                   const ModelSpec& model_spec);

}  // namespace quell::study
