// Closed-loop assembly and analysis for output feedback (thesis Appendix O, eqs. O-2 and O-4:
// T_yd and T_ud; Skogestad & Postlethwaite, Multivariable Feedback Control, 2nd ed., §3.2 and
// §4.7 for internal stability), on quell::close_loop; the FOL/FCL/ROL/RCL comparison of thesis
// sections 4.4–4.5; the sampled-data loop as in Franklin, Powell & Workman, "Digital Control of
// Dynamic Systems", 3rd ed., §6.3 (zoh plant, discretized controller).
#include "quell/control/loop_analysis.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

using Indices = std::vector<Eigen::Index>;

Indices all_positions(Eigen::Index count) {
  Indices positions(static_cast<std::size_t>(count));
  for (Eigen::Index k = 0; k < count; ++k) positions[static_cast<std::size_t>(k)] = k;
  return positions;
}

// The names of the efforts: the plant's control inputs, unless one repeats a performance output
// (then the default names, as quell's interconnections do).
std::vector<std::string> loop_output_names(const StateSpace& plant, const LoopSignals& s) {
  std::vector<std::string> names;
  for (const Eigen::Index i : s.performance)
    names.push_back(plant.output_names()[static_cast<std::size_t>(i)]);
  for (const Eigen::Index i : s.controls)
    names.push_back(plant.input_names()[static_cast<std::size_t>(i)]);
  const std::set<std::string> unique(names.begin(), names.end());
  if (unique.size() != names.size())
    return numbered_names("y", static_cast<Eigen::Index>(names.size()));
  return names;
}

// The loop of quell::close_loop (all plant inputs → all plant outputs, states [plant;
// controller]) with its outputs replaced by [performance; u], u = C_k x_k + D_k y_measured,
// and its inputs restricted to the disturbances.
StateSpace restrict_loop(const StateSpace& plant, const StateSpace& controller,
                         const LoopSignals& s, const StateSpace& loop) {
  const StateSpace measured = subsystem(loop, s.measured, s.disturbances);
  const StateSpace performance = subsystem(loop, s.performance, s.disturbances);
  const Eigen::Index n = loop.nx(), np = plant.nx(), z = performance.ny();
  const Eigen::Index outputs = z + controller.ny();
  Matrix C(outputs, n), D(outputs, performance.nu());
  C.topRows(z) = performance.C();
  D.topRows(z) = performance.D();
  C.bottomRows(controller.ny()) = controller.D() * measured.C();
  C.bottomRightCorner(controller.ny(), n - np) += controller.C();
  D.bottomRows(controller.ny()) = controller.D() * measured.D();
  return StateSpace(performance.A(), performance.B(), std::move(C), std::move(D), loop.Ts())
      .with_input_names(performance.input_names())
      .with_output_names(loop_output_names(plant, s))
      .with_state_names(loop.state_names());
}

Complex worst_pole(const ComplexVector& poles, bool discrete) {
  Complex worst(-std::numeric_limits<double>::infinity(), 0.0);
  double margin = -std::numeric_limits<double>::infinity();
  for (const Complex& pole : poles) {
    const double m = discrete ? std::abs(pole) - 1.0 : pole.real();
    if (m > margin) margin = m, worst = pole;
  }
  return worst;
}

double decibels(double gain) { return 20.0 * std::log10(gain); }

// An unstable loop is not simulated (it would overflow): no samples, peaks +inf.
LoopResponse unstable_response(const StateSpace& loop, const Vector& t) {
  return {{.t = t, .y = Matrix(0, loop.ny()), .x = Matrix()},
          Vector::Constant(loop.ny(), std::numeric_limits<double>::infinity())};
}

struct Assembled {
  ClosedLoop loop;
  StateSpace disturbance_loop;
};

Assembled assemble(const StateSpace& plant, const StateSpace& controller,
                   const LoopSignals& signals) {
  require(!signals.disturbances.empty() && !signals.performance.empty(),
          "loop: expected at least one disturbance input and one performance output, got {} and "
          "{}",
          signals.disturbances.size(), signals.performance.size());
  ClosedLoop loop = close_loop(plant, controller, signals.controls, signals.measured);
  StateSpace restricted = restrict_loop(plant, controller, signals, loop.sys);
  return {std::move(loop), std::move(restricted)};
}

}  // namespace

LoopSignals loop_signals(const StateSpace& plant, const std::vector<std::string>& disturbances,
                         const std::vector<std::string>& controls,
                         const std::vector<std::string>& measured,
                         const std::vector<std::string>& performance) {
  LoopSignals s;
  for (const auto& name : disturbances) s.disturbances.push_back(plant.input_index(name));
  for (const auto& name : controls) s.controls.push_back(plant.input_index(name));
  for (const auto& name : measured) s.measured.push_back(plant.output_index(name));
  for (const auto& name : performance) s.performance.push_back(plant.output_index(name));
  return s;
}

StateSpace disturbance_loop(const StateSpace& plant, const StateSpace& controller,
                            const LoopSignals& signals) {
  return assemble(plant, controller, signals).disturbance_loop;
}

StateSpace open_disturbance_loop(const StateSpace& plant, const LoopSignals& signals) {
  const StateSpace zero = StateSpace::gain(
      Matrix::Zero(Eigen::Index(signals.controls.size()), Eigen::Index(signals.measured.size())),
      plant.Ts());
  return disturbance_loop(plant, zero, signals);
}

LoopAnalysis analyze_loop(const StateSpace& plant, const StateSpace& controller,
                          const LoopSignals& signals) {
  Assembled assembled = assemble(plant, controller, signals);
  LoopAnalysis a{.disturbance_loop = std::move(assembled.disturbance_loop),
                 .poles = std::move(assembled.loop.poles),
                 .stable = assembled.loop.stable,
                 .worst_pole_margin = assembled.loop.worst_pole_margin};
  a.worst_pole = worst_pole(a.poles, plant.is_discrete());
  const Indices inputs = all_positions(a.disturbance_loop.nu());
  for (Eigen::Index i = 0; i < a.disturbance_loop.ny(); ++i)
    a.hinf_db.push_back(decibels(norm_hinf(subsystem(a.disturbance_loop, {i}, inputs)).value));
  a.hinf_db_total = decibels(norm_hinf(a.disturbance_loop).value);
  return a;
}

LoopResponse simulate_loop(const StateSpace& loop, const Matrix& d, const Vector& t) {
  SimulationResult response = lsim(loop, d, t);
  Vector peak = response.y.cwiseAbs().colwise().maxCoeff().transpose();
  return {std::move(response), std::move(peak)};
}

LoopComparison compare_loops(const StateSpace& full, const StateSpace& reduced,
                             const StateSpace& controller, const LoopSignals& signals,
                             const Matrix& d, const Vector& t) {
  const auto run = [&](const StateSpace& plant, const StateSpace& k) {
    LoopAnalysis analysis = analyze_loop(plant, k, signals);
    LoopResponse response = unstable_response(analysis.disturbance_loop, t);
    if (stability(analysis.disturbance_loop) != Stability::unstable)
      response = simulate_loop(analysis.disturbance_loop, d, t);
    return LoopCase{std::move(analysis), std::move(response)};
  };
  const StateSpace zero =
      StateSpace::gain(Matrix::Zero(controller.ny(), controller.nu()), controller.Ts());
  return {run(full, zero), run(full, controller), run(reduced, zero), run(reduced, controller)};
}

DiscreteLoop discretize_loop(const StateSpace& plant, const StateSpace& controller,
                             const LoopSignals& signals, double Ts,
                             const C2dOptions& controller_method) {
  StateSpace plant_d = c2d(plant, Ts, {.method = Discretization::zoh});
  StateSpace controller_d = c2d(controller, Ts, controller_method);
  LoopAnalysis analysis = analyze_loop(plant_d, controller_d, signals);
  return {std::move(plant_d), std::move(controller_d), std::move(analysis)};
}

}  // namespace quell
