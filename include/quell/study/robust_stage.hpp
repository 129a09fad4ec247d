// The robust analysis stage of a study (docs/case-file.md `uncertainty:`): the case's model with
// its uncertain physical parameters as the exact LFT (quell::uncertain_second_order over the
// modal coordinates), closed with the study's controller; the robust stability margin with the
// destabilizing physical values checked by the poles (MATLAB robstab; Packard & Doyle 1993), μ
// over frequency, the worst-case gain of the disturbance → performance channel against the
// nominal (MATLAB wcgain), and the Monte-Carlo check over the ranges (MATLAB usample), a second
// oracle, with the distribution of the performance output's RMS under the case's disturbance;
// and the same at each pose of the model array over the pose (robust_at_pose).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quell/lti/time_series.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/wcgain.hpp"
#include "quell/study/controller_stage.hpp"
#include "quell/study/histogram.hpp"
#include "quell/study/model_stage.hpp"
#include "quell/study/study_spec.hpp"

namespace quell::study {

struct StudyRobust {
  // Inputs [w; d; controls], outputs [z; e; measured outputs], d the controller's disturbance
  // input and e its performance output (a relative one, OUTPUT_rel, as the difference of the two
  // model outputs' rows): the plant `quell wcgain PLANT --controller K` takes (and `quell
  // robstab`, for which K on the last inputs and outputs leaves d → e aside). The modes whose
  // states feed no other state and no output are removed exactly (the free translation of a
  // base-relative output, as control_plant; with a payload too).
  UncertainModel plant;
  bool nominal_stable = false;  // the loop with every parameter at its nominal value
  Complex nominal_pole;         // that loop's rightmost pole
  // robstab of the loop (u = −(−K) y: the study's K, u = K y), the ranges growing about the
  // nominals; none when the nominal loop is unstable.
  std::optional<PhysicalRobustStability> stability;
  // wcgain of d → e (MATLAB wcgain): the worst parameter values and the Bode magnitudes of the
  // nominal and the worst loop; none when the nominal loop is unstable or wcgain failed
  // (`warnings`: wcgain needs the loop at the ranges' centres stable).
  std::optional<WorstCaseGain> worst_case;
  // spec.samples plants in the ranges, seeded: stability and the H∞/H2 norms of d → e.
  MonteCarloResult monte_carlo;
  // Per sample the RMS of e under the controller stage's disturbance (its closed-loop runs),
  // NaN for an unstable sample; its distribution over the stable ones.
  Vector performance_rms;
  GainDistribution performance_rms_distribution;
  Histogram performance_rms_histogram;  // of the stable samples' RMS (the report's figure)
  std::vector<std::string> warnings;    // what of the analysis could not be computed, and why
};

// Throws InvalidArgument naming the parameter for a mass at an output that is not a
// displacement, a mode the model does not have, a range that does not hold its nominal; as
// uncertain_second_order, robstab and monte_carlo. A failure of wcgain is a warning.
StudyRobust robust_stage(const UncertaintySpec& spec, const ModelSpec& model_spec,
                         const StudyModel& model, const ControllerSpec& controller_spec,
                         const StudyController& controller);

// The robust stage at one pose of the case's model array over the pose (UncertaintySpec::poses).
struct RobustAtPose {
  std::string pose;  // UncertainPose::label
  StudyRobust robust;
};

// The case's model at `pose` (model_stage of model_spec with the pose's joint values) and the
// robust stage of the same controller on it (designed at the case's own pose). Throws as
// model_stage and robust_stage.
RobustAtPose robust_at_pose(const UncertaintySpec& spec, const UncertainPose& pose,
                            const ModelSpec& model_spec, const ControllerSpec& controller_spec,
                            const StudyController& controller);

// The index of the pose of least margin: a pose whose nominal loop is unstable first (the first
// of them), then the least robstab margin (its lower bound on the grid). Throws InvalidArgument
// for no poses.
std::size_t worst_pose(const std::vector<RobustAtPose>& poses);

// The RMS of e (the plant's first output after Δ's) under the disturbance d on its first input
// after Δ's, for the plant at `values` (instantiate) closed with u = K y on its last inputs and
// outputs (lsim, zero initial state); NaN when that loop is unstable. Throws as instantiate.
double performance_rms(const UncertainModel& plant, const StateSpace& K,
                       const std::vector<double>& values, const TimeSeries& d);

}  // namespace quell::study
