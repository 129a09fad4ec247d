// The sampled-data loop with actuators, sensor and delay, stepped one sample at a time: the
// plant sampled once by zoh (Franklin, Powell & Workman, "Digital Control of Dynamic Systems",
// 3rd ed., §4.3: x[k+1] = Φ x[k] + Γ u[k] with Φ = e^{ATs}), the nonlinear parts (saturation,
// slew limit, quantization) evaluated at the samples as a real-time loop would. The order of
// the operations in one sample is stated in hardware_loop.hpp.
#include "quell/hardware/hardware_loop.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "quell/base/error.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/vibration/excitation.hpp"

namespace quell::hardware {
namespace {

using Index = Eigen::Index;
using Positions = std::vector<Index>;

// Two sample times are the same to this relative tolerance (they come from files and c2d).
constexpr double kSampleTimeRtol = 1e-9;

bool same_sample_time(double a, double b) {
  return std::abs(a - b) <= kSampleTimeRtol * std::max(std::abs(a), std::abs(b));
}

void require_positions(const Positions& positions, Index size, const char* list, const char* what) {
  std::set<Index> seen;
  for (const Index i : positions) {
    require(i >= 0 && i < size, "HardwareLoop: signals.{}: position {} is not a plant {} (0..{})",
            list, i, what, size - 1);
    require(seen.insert(i).second, "HardwareLoop: signals.{}: position {} is repeated", list, i);
  }
}

void require_signals(const StateSpace& plant, const LoopSignals& s) {
  require_positions(s.disturbances, plant.nu(), "disturbances", "input");
  require_positions(s.controls, plant.nu(), "controls", "input");
  require_positions(s.measured, plant.ny(), "measured", "output");
  require_positions(s.performance, plant.ny(), "performance", "output");
  require(!s.controls.empty() && !s.measured.empty(),
          "HardwareLoop: the loop needs at least one control and one measured output, found {} "
          "and {}",
          s.controls.size(), s.measured.size());
  const Matrix feedthrough = plant.D()(s.measured, s.controls);
  require(feedthrough.isZero(0.0),
          "HardwareLoop: the measured outputs have a feedthrough from the controls (max |D| "
          "{}): a sampled loop cannot solve that algebraic loop; measure a displacement or a "
          "velocity",
          feedthrough.cwiseAbs().maxCoeff());
}

StateSpace sampled(const StateSpace& plant, double Ts) {
  require(std::isfinite(Ts) && Ts > 0.0, "HardwareLoop: Ts must be finite and > 0, found {}", Ts);
  if (!plant.is_discrete()) return c2d(plant, Ts);
  require(same_sample_time(plant.Ts(), Ts),
          "HardwareLoop: the plant is discrete with Ts = {} s, the loop's Ts is {} s", plant.Ts(),
          Ts);
  return plant;
}

Eigen::SparseMatrix<double> sparse(const Matrix& A) {
  Eigen::SparseMatrix<double> S = A.sparseView(0.0, 0.0);
  S.makeCompressed();
  return S;
}

Index control_slot(const StateSpace& plant, const LoopSignals& s, const std::string& name) {
  const Index input = plant.input_index(name);
  const auto at = std::find(s.controls.begin(), s.controls.end(), input);
  std::vector<std::string> controls;
  for (const Index i : s.controls) controls.push_back(plant.input_names()[std::size_t(i)]);
  require(at != s.controls.end(),
          "HardwareLoop: actuator '{}': not one of the loop's control inputs ({})", name,
          fmt::join(controls, ", "));
  return at - s.controls.begin();
}

double joint_limit_from_table(const TorqueEnvelope& envelope, double table_last) {
  return 2.0 * std::numbers::pi * table_last / envelope.motor().gear_ratio;
}

// Saturation intervals and peaks of one actuator, sample by sample.
class SaturationTracker {
 public:
  explicit SaturationTracker(ActuatorReport& report) : report_(report) {}

  void add(double t, double Ts, double request, double applied, double limit) {
    const double ratio = limit == kUnlimited ? 0.0
                         : limit > 0.0       ? std::abs(request) / limit
                         : request != 0.0    ? kUnlimited
                                             : 0.0;
    report_.peak_request = std::max(report_.peak_request, std::abs(request));
    report_.peak_applied = std::max(report_.peak_applied, std::abs(applied));
    report_.worst_ratio = std::max(report_.worst_ratio, ratio);
    const bool saturated = applied != request;
    if (saturated && !open_) report_.saturation.push_back({.start = t});
    if (saturated) {
      ++saturated_samples_;
      auto& interval = report_.saturation.back();
      interval.worst_ratio = std::max(interval.worst_ratio, ratio);
      interval.end = t + Ts;
      interval.duration = interval.end - interval.start;
    }
    open_ = saturated;
  }

  void finish(Index samples) {
    report_.saturated_fraction =
        samples > 0 ? static_cast<double>(saturated_samples_) / static_cast<double>(samples) : 0.0;
    report_.feasible = report_.worst_ratio <= 1.0 && report_.peak_rate <= report_.max_rate &&
                       report_.peak_accel <= report_.max_accel;
  }

 private:
  ActuatorReport& report_;
  bool open_ = false;
  Index saturated_samples_ = 0;
};

// The controller's view of the measurements d samples late: a ring of d + 1 columns.
class DelayLine {
 public:
  DelayLine(Index channels, Index d) : ring_(Matrix::Zero(channels, d + 1)) {}
  // Stores the reading of sample k and returns that of k − d (zero before k = d).
  void push(Index k, const Vector& reading, Vector& delayed) {
    const Index slots = ring_.cols();
    ring_.col(k % slots) = reading;
    delayed = ring_.col((k + 1) % slots);
    if (k + 1 < slots) delayed.setZero();
  }

 private:
  Matrix ring_;
};

Matrix sensor_noise(const HardwareSetup& setup, Index channels, Index samples, double Ts) {
  if (!setup.sensor || setup.sensor->spec().noise_v == 0.0) return Matrix::Zero(samples, channels);
  Matrix noise(samples, channels);
  const SampleGrid grid{.fs = 1.0 / Ts, .duration = static_cast<double>(samples - 1) * Ts};
  for (Index j = 0; j < channels; ++j)
    noise.col(j) = gaussian_noise(setup.sensor->spec().noise_v, grid,
                                  setup.sensor_seed + static_cast<std::uint64_t>(j))
                       .values()
                       .col(0)
                       .head(samples);
  return noise;
}

void summarize(HardwareLoopResult& r, Index samples) {
  r.t.conservativeResize(samples);
  r.performance.conservativeResize(samples, Eigen::NoChange);
  r.measured.conservativeResize(samples, Eigen::NoChange);
  r.requested.conservativeResize(samples, Eigen::NoChange);
  r.applied.conservativeResize(samples, Eigen::NoChange);
  r.limit.conservativeResize(samples, Eigen::NoChange);
  r.joint_rate.conservativeResize(samples, Eigen::NoChange);
  r.joint_accel.conservativeResize(samples, Eigen::NoChange);
  const Index p = r.performance.cols();
  r.rms = Vector::Zero(p);
  r.peak = Vector::Zero(p);
  if (samples == 0) return;
  r.rms = (r.performance.colwise().squaredNorm() / static_cast<double>(samples)).cwiseSqrt();
  r.peak = r.performance.cwiseAbs().colwise().maxCoeff();
}

}  // namespace

HardwareLoop::HardwareLoop(const StateSpace& plant, const LoopSignals& signals, double Ts,
                           HardwareSetup setup)
    : plant_(sampled(plant, Ts)), signals_(signals), Ts_(Ts), setup_(std::move(setup)) {
  require_signals(plant_, signals_);
  require(setup_.delay_samples >= 0, "HardwareLoop: delay_samples must be ≥ 0, found {}",
          setup_.delay_samples);
  const auto& s = signals_;
  Phi_ = sparse(plant_.A());
  Gamma_u_ = plant_.B()(Eigen::all, s.controls);
  Gamma_d_ = plant_.B()(Eigen::all, s.disturbances);
  C_m_ = plant_.C()(s.measured, Eigen::all);
  D_md_ = plant_.D()(s.measured, s.disturbances);
  C_z_ = plant_.C()(s.performance, Eigen::all);
  D_zd_ = plant_.D()(s.performance, s.disturbances);
  D_zu_ = plant_.D()(s.performance, s.controls);
  resolved_.resize(s.controls.size());
  Positions joint_outputs;
  std::vector<bool> taken(s.controls.size(), false);
  for (const ActuatorSpec& a : setup_.actuators) {
    const Index slot = control_slot(plant_, s, a.control);
    require(!taken[std::size_t(slot)], "HardwareLoop: actuator '{}' is given twice", a.control);
    taken[std::size_t(slot)] = true;
    require(a.limit > 0.0, "HardwareLoop: actuator '{}': limit must be > 0, found {}", a.control,
            a.limit);
    require(a.slew_limit > 0.0, "HardwareLoop: actuator '{}': slew_limit must be > 0, found {}",
            a.control, a.slew_limit);
    Actuator& r = resolved_[std::size_t(slot)];
    r.limit = a.motor ? kUnlimited : a.limit;
    r.motor = a.motor;
    r.slew_limit = a.slew_limit;
    if (!a.motor) continue;
    require(!a.rate_output.empty(),
            "HardwareLoop: actuator '{}': a motor needs rate_output (the joint rate, rad/s)",
            a.control);
    r.rate_row = Index(joint_outputs.size());
    joint_outputs.push_back(plant_.output_index(a.rate_output));
    if (a.accel_output.empty()) continue;
    r.accel_row = Index(joint_outputs.size());
    joint_outputs.push_back(plant_.output_index(a.accel_output));
  }
  C_j_ = plant_.C()(joint_outputs, Eigen::all);
  D_jd_ = plant_.D()(joint_outputs, s.disturbances);
  D_ju_ = plant_.D()(joint_outputs, s.controls);
}

void HardwareLoop::require_run(const SampledController& controller, const Matrix& d,
                               const HardwareLoopOptions& options) const {
  const auto nm = Index(signals_.measured.size()), nu = Index(signals_.controls.size());
  require(same_sample_time(controller.Ts(), Ts_),
          "HardwareLoop::run: the controller's Ts is {} s, the loop's {} s", controller.Ts(), Ts_);
  require(controller.measurements() == nm && controller.commands() == nu,
          "HardwareLoop::run: the controller maps {} measurements to {} commands, the loop has "
          "{} measured outputs and {} controls",
          controller.measurements(), controller.commands(), nm, nu);
  require(d.rows() >= 1 && d.cols() == Index(signals_.disturbances.size()),
          "HardwareLoop::run: d must be samples × {} (one column per disturbance), found {} × {}",
          signals_.disturbances.size(), d.rows(), d.cols());
  require(d.allFinite(), "HardwareLoop::run: d must be finite");
  require(options.divergence_limit > 0.0,
          "HardwareLoop::run: divergence_limit must be > 0, found {}", options.divergence_limit);
}

HardwareLoopResult HardwareLoop::prepared_result(Index N) const {
  const auto& s = signals_;
  const auto nm = Index(s.measured.size()), nu = Index(s.controls.size());
  HardwareLoopResult r;
  r.t = Vector::LinSpaced(N, 0.0, Ts_ * double(N - 1));
  r.performance.resize(N, Index(s.performance.size()));
  r.measured.resize(N, nm);
  r.requested.resize(N, nu);
  r.applied.resize(N, nu);
  r.limit.resize(N, nu);
  r.joint_rate = Matrix::Zero(N, nu);
  r.joint_accel = Matrix::Zero(N, nu);
  for (const Index i : s.performance) r.performance_names.push_back(plant_.output_names()[i]);
  for (const Index i : s.controls) r.control_names.push_back(plant_.input_names()[i]);
  r.actuators.resize(std::size_t(nu));
  for (Index j = 0; j < nu; ++j) {
    ActuatorReport& a = r.actuators[std::size_t(j)];
    a.control = r.control_names[std::size_t(j)];
    if (const auto& motor = resolved_[std::size_t(j)].motor) {
      a.max_rate = motor->max_joint_rate();
      a.max_accel = joint_limit_from_table(*motor, motor->motor().dynamic.accel_rev_s2.tail(1)(0));
    }
  }
  return r;
}

// The ideal limit, or the motor's envelope at the joint's ω[k] and α[k] (recorded in r with
// their peaks); rate_before carries ω[k − 1] for the backward difference.
double HardwareLoop::amplitude_limit(Index j, Index k, const Vector& joint, double& rate_before,
                                     HardwareLoopResult& r) const {
  const Actuator& act = resolved_[std::size_t(j)];
  if (!act.motor) return act.limit;
  const double rate = joint(act.rate_row);
  const double accel = act.accel_row >= 0 ? joint(act.accel_row)
                       : k > 0            ? (rate - rate_before) / Ts_
                                          : 0.0;
  rate_before = rate;
  r.joint_rate(k, j) = rate;
  r.joint_accel(k, j) = accel;
  ActuatorReport& report = r.actuators[std::size_t(j)];
  report.peak_rate = std::max(report.peak_rate, std::abs(rate));
  report.peak_accel = std::max(report.peak_accel, std::abs(accel));
  return act.motor->max_joint_torque(rate, accel);
}

HardwareLoopResult HardwareLoop::run(SampledController& controller, const Matrix& d,
                                     const HardwareLoopOptions& options) const {
  const auto& s = signals_;
  const Index N = d.rows(), nm = Index(s.measured.size()), nu = Index(s.controls.size());
  require_run(controller, d, options);
  controller.reset();

  HardwareLoopResult r = prepared_result(N);
  std::vector<SaturationTracker> trackers(r.actuators.begin(), r.actuators.end());

  const Matrix noise = sensor_noise(setup_, nm, N, Ts_);
  DelayLine delay(nm, setup_.delay_samples);
  Vector x = Vector::Zero(plant_.nx()), next(plant_.nx());
  Vector m(nm), reading(nm), y(nm), request(nu), u = Vector::Zero(nu), joint(C_j_.rows());
  Vector rate_before = Vector::Zero(nu), limits(nu), z(s.performance.size());
  Index k = 0;
  for (; k < N; ++k) {
    const auto dk = d.row(k).transpose();
    m.noalias() = C_m_ * x;
    m.noalias() += D_md_ * dk;
    for (Index i = 0; i < nm; ++i)
      reading(i) = setup_.sensor
                       ? setup_.sensor->displacement(setup_.sensor->read(m(i), noise(k, i)).counts)
                       : m(i);
    delay.push(k, reading, y);
    controller.step(y, request);
    if (!request.allFinite()) break;
    joint.noalias() = C_j_ * x;
    joint.noalias() += D_jd_ * dk;
    joint.noalias() += D_ju_ * u;  // u is still u[k − 1]
    for (Index j = 0; j < nu; ++j) {
      limits(j) = amplitude_limit(j, k, joint, rate_before(j), r);
      const double slew = resolved_[std::size_t(j)].slew_limit * Ts_;
      u(j) = std::clamp(std::clamp(request(j), u(j) - slew, u(j) + slew), -limits(j), limits(j));
    }
    z.noalias() = C_z_ * x;
    z.noalias() += D_zd_ * dk;
    z.noalias() += D_zu_ * u;
    next.noalias() = Phi_ * x;
    next.noalias() += Gamma_u_ * u;
    next.noalias() += Gamma_d_ * dk;
    if (!z.allFinite() || z.cwiseAbs().maxCoeff() > options.divergence_limit || !next.allFinite())
      break;
    for (Index j = 0; j < nu; ++j)
      trackers[std::size_t(j)].add(r.t(k), Ts_, request(j), u(j), limits(j));
    r.performance.row(k) = z.transpose();
    r.measured.row(k) = y.transpose();
    r.requested.row(k) = request.transpose();
    r.applied.row(k) = u.transpose();
    r.limit.row(k) = limits.transpose();
    x.swap(next);
  }
  r.diverged = k < N;
  r.diverged_at = r.diverged ? Ts_ * double(k) : 0.0;
  summarize(r, k);
  for (auto& tracker : trackers) tracker.finish(k);
  return r;
}

HardwareLoopResult simulate_hardware_loop(const StateSpace& plant, const LoopSignals& signals,
                                          SampledController& controller, const Matrix& d,
                                          const HardwareSetup& setup,
                                          const HardwareLoopOptions& options) {
  return HardwareLoop(plant, signals, controller.Ts(), setup).run(controller, d, options);
}

}  // namespace quell::hardware
