// The typed, validated specification of a study: what a case file of `quell run` says
// (docs/case-file.md), from the model to the sampled loop with the hardware. Paths are absolute
// or relative to the working directory (the reader resolves them against the case file); every
// field has the documented default. quell/study/case_reader.hpp makes one from a case file;
// quell/study/run_study.hpp runs it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quell/identification/measured_experiments.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/reduction/modred.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell/study/model_spec.hpp"
#include "quell/study/weight_spec.hpp"
#include "quell/vibration/excitation.hpp"
#include "quell/vibration/iso8608.hpp"

namespace quell::study {

struct SineComponent {
  double amplitude = 0.0;
  double frequency_hz = 0.0;
  double phase = 0.0;  // rad
};

// The excitation of the comparison and closed-loop runs: a sum of sines at one plant input.
struct ExcitationSpec {
  std::string input;  // the plant input it drives (a name of model.inputs)
  double dt = 0.0;    // s, sample step of the input and of every simulation
  double duration = 0.0;
  std::vector<SineComponent> sines;
};

struct ReductionSpec {
  ReductionMethod method = ReductionMethod::match_dc;
  std::optional<Eigen::Index> order;
  std::optional<double> tol;
  RigidSelection rigid;
  std::optional<Eigen::Index> truncated_order;  // also the modal "Truncated" model (thesis 3.9)
};

// H∞ mixed sensitivity in augw's disturbance form (quell::noisy_plant, docs/hinf-designs.md):
//   y = G [scale·d̃; controls] + Wn n,   z = [Ws y₁; Wu u₁; …; Wu u_k],   u = K y,
// y = [the performance output; the other measured outputs], Ws on the first.
struct HinfSpec {
  std::vector<std::string> controls;  // the plant inputs the controller drives
  double disturbance_scale = 1.0;     // disturbance units per unit of w
  WeightSpec performance;             // Ws on the measured output
  std::vector<WeightSpec> effort;     // Wu: one for every control, or one per control
  // Wn: the sensor noise (needed when D21 = 0): none, one for every measured output, or one per
  // measured output (in the order output, then measured).
  std::vector<WeightSpec> noise;
};

struct ControllerReductionSpec {
  ModredMethod method = ModredMethod::match_dc;
  Eigen::Index order = 0;
};

struct DiscretizationSpec {
  double sample_time = 0.0;  // s
  Discretization method = Discretization::tustin;
};

// The controller: LQG (only the measured output fed back) or H∞ mixed sensitivity, designed on
// the reduced model of the control plant and always verified on the full one (FOL/FCL/ROL/RCL).
struct ControllerSpec {
  enum class Type { lqg, hinf };
  Type type = Type::lqg;
  std::string control_input;  // lqg: the plant input the controller drives
  double q_output = 1.0;      // lqg: output weight Qy (every output)
  double r = 1.0;             // lqg: control weight R
  double qn = 1.0;            // lqg: process noise on the control input
  double rn = 1e-10;          // lqg: measurement noise
  HinfSpec hinf;
  std::string output;       // the measured and performance output (default: the first output)
  std::string relative_to;  // a DOF: measure output − (that DOF's same quantity); "" for none
  std::vector<std::string> measured;         // hinf: more measured outputs, after `output`
  std::optional<Eigen::Index> design_order;  // the reduced design model (default reduction.order)
  std::optional<ControllerReductionSpec> reduce;
  std::optional<DiscretizationSpec> discretize;
};

// The disturbance of the closed-loop runs and of the vibration evaluation: a generator of
// quell/vibration (seeded) or a CSV column, held between its samples on the grid of dt.
struct DisturbanceSpec {
  enum class Signal { uniform, gaussian, sine, stepped, swept, iso8608, csv };
  std::string input;  // the plant input it drives
  Signal signal = Signal::uniform;
  double amplitude = 1.0;      // uniform: ±amplitude; gaussian: σ; sines: amplitude
  double dt = 0.0;             // s, the simulation grid
  double duration = 0.0;       // s
  std::optional<double> hold;  // s, the generator's sample step (default dt)
  std::uint64_t seed = default_excitation_seed;
  double frequency = 0.0;               // sine, Hz
  std::vector<double> frequencies;      // stepped, Hz
  double dwell = 0.0;                   // stepped, s
  double f0 = 0.0, f1 = 0.0;            // swept, Hz
  SweepLaw law = SweepLaw::linear;      // swept
  RoadClass road_class = RoadClass::C;  // iso8608
  double speed = 10.0;                  // iso8608, m/s
  std::string file, column;             // csv (column: default the second)
};

// The vibration evaluation of the closed loop: the frequency response (transmissibility for a
// base input) open vs closed on a log grid plus the loop's resonances, its peaks, the random
// estimate and the PSD of the output (Welch, MATLAB pwelch defaults).
struct VibrationSpec {
  double fmin = 0.1;               // Hz
  std::optional<double> fmax;      // Hz; default 1.5 × the highest modal frequency
  Eigen::Index points = 600;       // log grid
  double min_prominence_db = 6.0;  // peaks table
  std::size_t max_peaks = 6;
};

// The sampled-data loop with the hardware (quell/hardware/hardware_loop.hpp, docs/hardware.md):
// the controller sampled at the disturbance's dt, the plant held by a zoh, the actuators, the
// sensor chain and the loop delay; run under the case's disturbance.
struct HardwareSpec {
  std::string actuators;             // actuator-set file ("" for none)
  std::string sensor;                // sensor-chain file ("" for none)
  double delay = 0.0;                // s, a whole number of samples
  std::vector<std::string> outputs;  // more plant outputs (the motors' rate, acceleration)
};

// The identification of the measured structure (docs/case-file.md `identify:`): a discrete model
// of the records by subspace identification (quell ident), the stabilization diagram over model
// orders (quell modes), and the identified modes against the case model's at the sensors.
struct IdentifySpec {
  // n4sid, moesp: subspace identification of time records; vf: vector fitting of a measured
  // frequency response table (quell fitfrf), when the time series are not kept; era: the
  // eigensystem realization of one impulse-response or free-decay record (quell era).
  enum class Method { n4sid, moesp, vf, era };
  std::vector<std::string> data;             // the records (CSV: t, named columns): experiments
  std::vector<std::string> inputs, outputs;  // their input and output columns (vf: the NAMEs)
  Method method = Method::n4sid;
  std::string frf;          // vf: the table (f in Hz, then NAME_re, NAME_im per output)
  double fs = 0.0;          // vf: the measurement's sample rate, Hz: a discrete model at Ts = 1/fs
  bool free_decay = false;  // era: the record is a free decay y_k = C A^k x0, not h_k
  Eigen::Index order = 0;   // states of the model; 0: auto (the largest singular value gap; not vf)
  Eigen::Index min_order = 2;   // the stabilization diagram's orders
  Eigen::Index max_order = 20;  //
  Eigen::Index block_rows = 0;  // 0: n4sid's default (those of max_order for the diagram)
  RecordHandling handling;      // resample, detrend, decimate
  std::string sensor;           // a sensor-chain file: the outputs are its ADC counts ("": none)
  // The case model's outputs the record's outputs measure, in order (default: the same names)
  // and its input the record's first input drives (default: the model's first input).
  std::vector<std::string> model_outputs;
  std::string model_input;
};

// An uncertain physical parameter of the case's model (docs/case-file.md `uncertainty:`), entering
// its mass, damping or stiffness matrix affinely (quell::uncertain_second_order, exact LFT): a
// lumped mass at the DOF of a displacement output (the pattern φφᵀ of that output's modal row), a
// mode's modal stiffness ω² (a joint or spring stiffness in a modal model whose mode is that
// joint) or a mode's damping ratio ζ (the pattern 2ω e eᵀ on C = diag(2ζω)); or an input's
// actuator gain relative to the model's (quell::actuator_gain).
struct UncertainParameterSpec {
  enum class Kind { mass, stiffness, damping, gain };
  std::string name;
  Kind kind = Kind::mass;
  std::string output;     // mass: the displacement output at the mass
  Eigen::Index mode = 0;  // stiffness, damping: the mode (1-based)
  std::string input;      // gain: the model input
  // default 0 (mass), the mode's ω² (stiffness) or ζ (damping), 1 (gain)
  std::optional<double> nominal;
  std::optional<double> lower, upper;  // the range, or
  std::optional<double> percent;       // nominal ± percent %
};

// A loop delay of at most max_delay s at control inputs of the controller (docs/case-file.md
// `uncertainty:`, an entry `{name, delay}`): multiplicative input uncertainty with the delay's
// cover (quell::add_loop_delay).
struct DelaySpec {
  std::string name;
  double max_delay = 0.0;           // s, > 0
  std::vector<std::string> inputs;  // control inputs; empty: every control of the controller
};

// A pose of the structure at which the robust analysis is repeated (docs/case-file.md
// `uncertainty.poses`): the model's pose with the joints the entry names at its values.
struct UncertainPose {
  std::string pose;   // every joint variable "NAME=VALUE,..." in rad or m (ModelSpec::pose)
  std::string label;  // fem::format_pose: "q3=30 deg,q4=0 m"
};

// The robust analysis of the controller (MATLAB robstab, usample): the margin over the
// parameters with the destabilizing physical values, μ over frequency, the Monte-Carlo check.
struct UncertaintySpec {
  std::vector<UncertainParameterSpec> parameters;
  std::vector<DelaySpec> delays;  // after the parameters in the analyses' values
  // The model array over the structure's pose (MATLAB's uss array over a non-affine variable):
  // the same analysis of the same controller at each of these poses (none: the model's pose).
  std::vector<UncertainPose> poses;
  int samples = 200;       // Monte-Carlo plants
  std::uint64_t seed = 1;  // of their generator and of μ's lower-bound restarts
  // robstab's margin also certified over every frequency (RobstabOptions::certify). None: where
  // every range is about its nominal (one more sweep); a nominal off its range's centre needs a
  // level search of certified sweeps, whose cost varies by orders (2.0 s for quell's 5-DOF arm
  // under a payload, 20–39 s for examples/two_link/case_robust.yaml, 6 min for
  // examples/five_dof/case_robust.yaml), so it is asked for with true.
  std::optional<bool> certify;
};

struct StudySpec {
  std::string file;  // the case file, as given (the source name of parse_case)
  std::string title;
  ModelSpec model;
  std::optional<ReductionSpec> reduction;
  std::optional<ExcitationSpec> excitation;
  double newmark_gamma = 0.005;  // the reference transient (ANSYS TINTP)
  bool reference = true;         // run the Newmark reference when there is an excitation
  std::optional<ControllerSpec> controller;
  std::optional<DisturbanceSpec> disturbance;
  VibrationSpec vibration;
  std::optional<HardwareSpec> hardware;
  std::optional<IdentifySpec> identify;
  std::optional<UncertaintySpec> uncertainty;
};

}  // namespace quell::study
