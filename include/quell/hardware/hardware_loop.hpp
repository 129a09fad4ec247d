// The sampled-data closed loop with the real hardware in it (issue 7): a continuous plant held by
// a zero-order hold at the controller's sample time Ts (Franklin, Powell & Workman, "Digital
// Control of Dynamic Systems", 3rd ed., §4.3 and §6.3: the plant is sampled exactly once, c2d
// zoh), the measured outputs through an optional sensor chain (quantization, the amplifier's
// clip, seeded noise), an exact loop delay of d samples, any SampledController (the discrete
// model in double precision, or the generated C code of the codegen module), and the commands
// through optional actuators: an ideal ±limit, or a geared stepper motor whose torque envelope
// depends on the joint's current rate and acceleration (TorqueEnvelope), each with an optional
// slew-rate limit. The run reports when and how long each actuator saturated and whether the
// motors could have delivered what the controller asked.
//
//   const LoopSignals s = loop_signals(plant, {"d"}, {"m2", "m3"}, {"tip_rel"}, {"tip_rel"});
//   HardwareSetup hw{.actuators = {{.control = "m2", .motor = TorqueEnvelope(motor),
//                                   .rate_output = "m2_rate", .accel_output = "m2_acc"}},
//                    .sensor = read_sensor_chain("examples/sensors/bk4370_arduino.yaml"),
//                    .delay_samples = 2};
//   const HardwareLoop loop(plant, s, Ts, hw);                 // c2d once
//   StateSpaceController k(c2d(K, Ts, {.method = Discretization::tustin}));
//   const HardwareLoopResult r = loop.run(k, d);               // d: samples × disturbances
//   r.actuators[0].saturation, r.actuators[0].feasible, r.rms(0), r.peak(0)
//
// One sample k (t_k = k·Ts), in this order:
//   1. m[k] = C_m x[k] + D_md d[k]                    the measured outputs (D_mu must be 0)
//   2. ŷ[k] = sensor(m[k])                             read → counts → displacement, per channel
//   3. y[k] = ŷ[k − d]  (0 for k < d)                  the loop delay, on the measurement side:
//                                                      the same as discrete_delay(d, Ts) in
//                                                      series before the controller
//   4. r[k] = controller.step(y[k])                    the requested efforts
//   5. ω[k], α[k] = the rate and acceleration outputs at x[k], d[k] and the previously applied
//      u[k − 1] (their feedthrough from u[k] would be an algebraic loop); the backward difference
//      (ω[k] − ω[k − 1])/Ts when no acceleration output is named
//   6. u[k] = clamp(clamp(r[k], u[k − 1] ± slew·Ts), ±limit(ω[k], α[k]))   the applied efforts
//      (u[−1] = 0; the amplitude limit wins over the slew limit)
//   7. z[k] = C_z x[k] + D_zd d[k] + D_zu u[k]        the performance outputs
//   8. x[k + 1] = Φ x[k] + Γ_u u[k] + Γ_d d[k]        Φ = e^{A Ts} stored sparse: a modal plant
//      costs O(n) per sample (its 2×2 blocks), not O(n²)
// Without actuators, sensor and delay the run equals lsim of discretize_loop's closed loop.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "quell/control/loop_analysis.hpp"
#include "quell/hardware/sensor_chain.hpp"
#include "quell/hardware/torque_envelope.hpp"
#include "quell/simulation/sampled_controller.hpp"

namespace quell::hardware {

inline constexpr double kUnlimited = std::numeric_limits<double>::infinity();

// The actuator behind one control input. Without `motor` it is an ideal saturation |u| ≤ limit
// (a ±2 N·m torque source, say; limit = kUnlimited for none). With `motor` the limit at each
// sample is motor->max_joint_torque(ω, α), ω and α read from the plant outputs named here
// (the joint's rotation rate in rad/s and acceleration in rad/s², e.g. "m2_rate=dof6:vel" and
// "m2_acc=dof6:acc" in the plant spec), and `limit` is ignored. Units of u: the plant input's
// (N·m for a joint moment).
struct ActuatorSpec {
  std::string control;        // the plant input it drives: one of the loop's controls
  double limit = kUnlimited;  // > 0
  std::optional<TorqueEnvelope> motor;
  std::string rate_output;   // plant output, rad/s: required with a motor
  std::string accel_output;  // plant output, rad/s²: "" = the backward difference of the rate
  double slew_limit = kUnlimited;  // |u[k] − u[k − 1]| ≤ slew_limit·Ts, units/s, > 0
};

struct HardwareSetup {
  std::vector<ActuatorSpec> actuators;  // at most one per control; the others apply r[k] as is
  // Every measured output goes through this chain (the tip displacement in m); the chain's own
  // sample_rate_hz is not used: it is read once per controller sample.
  std::optional<SensorChain> sensor;
  std::uint64_t sensor_seed = 1;   // measured channel j draws gaussian_noise(σ, ·, seed + j)
  Eigen::Index delay_samples = 0;  // d ≥ 0 (lti/delay.hpp delay_samples turns seconds into d)
};

struct HardwareLoopOptions {
  // The run stops as diverged when a performance output exceeds this in magnitude, or when
  // anything becomes non-finite (never returned): > 0.
  double divergence_limit = kUnlimited;
};

// One stretch of consecutive saturated samples (applied ≠ requested).
struct SaturationInterval {
  double start = 0.0;        // s, t of its first sample
  double end = 0.0;          // s, t of the first sample after it (the end of the run + Ts)
  double duration = 0.0;     // end − start
  double worst_ratio = 0.0;  // max over it of |r[k]| / limit(ω[k], α[k]) (< 1: slew-limited)
};

// Per control input, over the run (ideal and unlimited actuators included).
struct ActuatorReport {
  std::string control;
  std::vector<SaturationInterval> saturation;
  double saturated_fraction = 0.0;  // saturated samples / samples
  double peak_request = 0.0;        // max |r[k]|
  double peak_applied = 0.0;        // max |u[k]|
  // max |r[k]| / limit(ω[k], α[k]): > 1 means the controller asked for more than the actuator
  // had at that moment (+inf where the limit was 0, a motor above its rate range; 0 unlimited).
  double worst_ratio = 0.0;
  // Motors only (0 otherwise): the peaks of |ω| and |α| at the joint and the table's limits
  // there: 2π·(last speed)/N and 2π·(last acceleration)/N.
  double peak_rate = 0.0, peak_accel = 0.0;
  double max_rate = kUnlimited, max_accel = kUnlimited;
  // worst_ratio ≤ 1, peak_rate ≤ max_rate and peak_accel ≤ max_accel: the actuator could have
  // delivered every request (the feasibility report of issue 7).
  bool feasible = true;
};

struct HardwareLoopResult {
  Vector t;                        // samples: t_k = k·Ts (shorter than d when diverged)
  Matrix performance;              // samples × performance outputs: z
  Matrix measured;                 // samples × measured: y[k], what the controller received
  Matrix requested, applied;       // samples × controls: r and u
  Matrix limit;                    // samples × controls: the amplitude limit (kUnlimited: none)
  Matrix joint_rate, joint_accel;  // samples × controls: ω and α of the motors (0 otherwise)
  std::vector<std::string> performance_names, control_names;  // the plant's signal names
  std::vector<ActuatorReport> actuators;                      // one per control, in order
  Vector rms, peak;  // per performance output, over the samples returned
  bool diverged = false;
  double diverged_at = 0.0;  // s, t of the sample that diverged (when diverged)
};

// The loop, discretized once; run() may be called many times (the actuator-aware design does).
class HardwareLoop {
 public:
  // plant: continuous (sampled here by zoh at Ts) or discrete with sample time Ts; `signals`
  // positions in it (loop_signals). Throws InvalidArgument naming the signal or field for: Ts
  // not > 0 and finite, positions out of range or repeated, a feedthrough D from the controls
  // to the measured outputs (no algebraic loop in a sampled loop), an actuator whose control is
  // not one of the loop's controls (listing them) or repeated, a motor without rate_output, an
  // unknown rate/acceleration output (listing the plant's outputs), a limit or slew_limit not
  // > 0, a negative delay; and as c2d.
  HardwareLoop(const StateSpace& plant, const LoopSignals& signals, double Ts,
               HardwareSetup setup = {});

  // The run over the rows of d (samples × disturbances, on t_k = k·Ts), zero initial state;
  // the controller is reset() first. Throws InvalidArgument for a controller whose Ts, number
  // of measurements or commands do not fit, or a d of the wrong width, empty or not finite.
  HardwareLoopResult run(SampledController& controller, const Matrix& d,
                         const HardwareLoopOptions& options = {}) const;

  double Ts() const { return Ts_; }
  const StateSpace& sampled_plant() const { return plant_; }  // c2d(plant, Ts, zoh)
  const LoopSignals& signals() const { return signals_; }
  const HardwareSetup& setup() const { return setup_; }

 private:
  // An ActuatorSpec resolved: rows of C_j_ for its rate and acceleration (−1: none).
  struct Actuator {
    double limit = kUnlimited;
    std::optional<TorqueEnvelope> motor;
    Eigen::Index rate_row = -1, accel_row = -1;
    double slew_limit = kUnlimited;
  };

  void require_run(const SampledController& controller, const Matrix& d,
                   const HardwareLoopOptions& options) const;
  HardwareLoopResult prepared_result(Eigen::Index samples) const;
  double amplitude_limit(Eigen::Index control, Eigen::Index k, const Vector& joint,
                         double& rate_before, HardwareLoopResult& r) const;

  StateSpace plant_;
  LoopSignals signals_;
  double Ts_ = 0.0;
  HardwareSetup setup_;
  Eigen::SparseMatrix<double> Phi_;
  Matrix Gamma_u_, Gamma_d_;  // B columns of the controls and the disturbances
  Matrix C_m_, D_md_, C_z_, D_zd_, D_zu_;
  Matrix C_j_, D_jd_, D_ju_;        // the motors' rate and acceleration outputs
  std::vector<Actuator> resolved_;  // one per control
};

// HardwareLoop(plant, signals, controller.Ts(), setup).run(controller, d, options).
HardwareLoopResult simulate_hardware_loop(const StateSpace& plant, const LoopSignals& signals,
                                          SampledController& controller, const Matrix& d,
                                          const HardwareSetup& setup = {},
                                          const HardwareLoopOptions& options = {});

}  // namespace quell::hardware
