// The fixed-point scaling of fixed_point_scaling.hpp: ℓ1 (peak-gain) scaling of the states and
// outputs (Jackson 1970; Gevers & Li 1993, ch. 3), one Q format per accumulation row chosen from
// the row's ℓ1 norm so that its accumulator cannot overflow, and the first-order error bound of
// the quantized coefficients, the input quantization and the roundings.
#include "quell/codegen/fixed_point_scaling.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "codegen/impulse_sums.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/eigenvalues.hpp"
#include "quell/lti/delay.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/lti/minreal.hpp"

namespace quell::codegen {
namespace {

// The largest row shift: the rounding constant 2^(s−1) and the accumulator (|acc| ≤ 2^2F) in the
// 32-bit (Q15) or 64-bit (Q31) accumulator, one bit spare.
int max_shift(FixedPointFormat format) { return format == FixedPointFormat::q15 ? 30 : 62; }

int exponent_of(double bound, double headroom) {
  return bound > 0.0 ? int(std::ceil(std::log2(headroom * bound))) : 0;
}

std::vector<int> exponents(const Vector& bounds, double headroom) {
  std::vector<int> e;
  for (const double b : bounds) e.push_back(exponent_of(b, headroom));
  return e;
}

Vector lsbs(const std::vector<int>& e, int F) {
  Vector v(Eigen::Index(e.size()));
  for (std::size_t i = 0; i < e.size(); ++i) v[Eigen::Index(i)] = std::ldexp(1.0, e[i] - F);
  return v;
}

// One accumulation row: the real coefficients (from source values to the destination's value)
// with the sources' and the destination's LSBs.
struct QuantizedRow {
  std::vector<std::int64_t> coefficients;
  int shift = 0;
  std::vector<double> errors;  // (quantized − exact) in real units, per coefficient
};

QuantizedRow quantize_row(const Vector& c, const Vector& source_lsb, double destination_lsb,
                          FixedPointFormat format, std::string_view row) {
  const int F = fraction_bits(format);
  const Vector scaled = c.cwiseProduct(source_lsb) / destination_lsb;  // c'_j
  const double l1 = scaled.cwiseAbs().sum();
  const int k = l1 > 0.0 ? int(std::ceil(std::log2(l1))) : 0;
  require(k < F,
          "fixed point: the row of {} gains {:.3g} of its own LSBs per source LSB, more than the "
          "{} bits of {} allow: the controller cannot be scaled (scale its inputs)",
          row, l1, F, to_string(format));
  QuantizedRow q{.shift = std::min(F - k, max_shift(format))};
  const double top = std::ldexp(1.0, F) - 1.0;
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    const double value = std::clamp(std::round(std::ldexp(scaled[j], q.shift)), -top, top);
    q.coefficients.push_back(std::int64_t(value));
    q.errors.push_back(std::ldexp(value, -q.shift) * destination_lsb / source_lsb[j] - c[j]);
  }
  return q;
}

void check_options(const ControllerRealization& r, const FixedPointOptions& o) {
  require(r.controller.is_discrete(), "fixed_point_scaling: the realization must be discrete");
  require(std::isfinite(o.headroom) && o.headroom >= 1.0,
          "fixed_point_scaling: the headroom must be finite and >= 1, found {}", o.headroom);
  require(o.horizon >= 1, "fixed_point_scaling: the horizon must be >= 1 sample, found {}",
          o.horizon);
}

// The range of each signal (`field`, e.g. input_range: one per `signal`), or one for all: the
// expanded vector, each entry finite and > 0.
Vector expand_range(const Vector& given, Eigen::Index count, std::string_view field,
                    std::string_view signal) {
  const Vector range = given.size() == 1 ? Vector(Vector::Constant(count, given[0])) : given;
  require(range.size() == count,
          "fixed_point_scaling: the {} has {} entries, expected one per {} ({})", field,
          given.size(), signal, count);
  for (Eigen::Index l = 0; l < range.size(); ++l)
    require(std::isfinite(range[l]) && range[l] > 0.0,
            "fixed_point_scaling: {}[{}] must be finite and > 0, found {}", field, l, range[l]);
  return range;
}

void check_not_integrating(const ControllerRealization& r) {
  std::vector<std::string> marginal;
  for (std::size_t j = 0; j < r.integrating.size(); ++j)
    if (r.integrating[j]) marginal.push_back(r.controller.state_names()[j]);
  require(marginal.empty(),
          "fixed point: the controller cannot be scaled: the states {} belong to marginal or "
          "unstable modes, whose peak is unbounded (use float32, a stable controller, or the "
          "closed-loop scaling with the plant)",
          fmt::join(marginal, ", "));
}

void require_converged(const detail::ImpulseSums& sums, std::string_view what) {
  require(sums.converged || sums.state_l1.rows() == 0,
          "fixed point: the {} cannot be scaled: its impulse response has not decayed within {} "
          "samples (a pole too close to the unit circle), so the state bounds are not finite",
          what, sums.horizon);
}

// What the scaling needs from either the controller alone or the closed loop: the peaks of the
// states x̄, commands ū and measurements ȳ, and how a per-step error of a state (state_error,
// m×n) or of a command (command_error, m×m) reaches the commands, summed over time.
struct Peaks {
  Vector state, command, measurement;
  Matrix state_error, command_error;
  Eigen::Index horizon = 0;
};

Peaks open_loop_peaks(const StateSpace& K, const Vector& range, Eigen::Index horizon) {
  const detail::ImpulseSums sums = detail::impulse_sums(K, horizon);
  require_converged(sums, "controller");
  return {sums.state_l1 * range, (K.D().cwiseAbs() + sums.gain_l1) * range, range,
          sums.output_l1,        Matrix::Identity(K.ny(), K.ny()),          sums.horizon};
}

// The rows of one accumulation group: the integer matrix, the shifts and the coefficient errors.
struct QuantizedRows {
  IntegerMatrix integers;
  std::vector<int> shifts;
  Matrix errors;
};

QuantizedRows quantize_rows(const Matrix& coefficients, const Vector& source_lsb,
                            const Vector& destination_lsb, FixedPointFormat format,
                            std::string_view what, const std::vector<std::string>& names) {
  QuantizedRows q{IntegerMatrix(coefficients.rows(), coefficients.cols()),
                  {},
                  Matrix(coefficients.rows(), coefficients.cols())};
  for (Eigen::Index i = 0; i < coefficients.rows(); ++i) {
    const QuantizedRow row = quantize_row(
        coefficients.row(i).transpose(), source_lsb, destination_lsb[i], format,
        fmt::format("{} {}", what,
                    std::size_t(i) < names.size() ? names[std::size_t(i)] : std::to_string(i + 1)));
    for (Eigen::Index j = 0; j < coefficients.cols(); ++j) {
      q.integers(i, j) = row.coefficients[std::size_t(j)];
      q.errors(i, j) = row.errors[std::size_t(j)];
    }
    q.shifts.push_back(row.shift);
  }
  return q;
}

}  // namespace

FixedPointFormat parse_fixed_point_format(std::string_view name) {
  if (name == "q15") return FixedPointFormat::q15;
  if (name == "q31") return FixedPointFormat::q31;
  throw InvalidArgument(
      fmt::format("fixed point: unknown format '{}', expected one of q15, q31", name));
}

const char* to_string(FixedPointFormat format) {
  return format == FixedPointFormat::q15 ? "q15" : "q31";
}

int fraction_bits(FixedPointFormat format) { return format == FixedPointFormat::q15 ? 15 : 31; }

std::int64_t to_fixed(double value, double lsb, FixedPointFormat format) {
  if (std::isnan(value)) return 0;
  const double top = std::ldexp(1.0, fraction_bits(format));
  return std::int64_t(std::clamp(std::round(value / lsb), -top, top - 1.0));
}

namespace {

// The Q formats and integer rows for the given peaks (the one scaling routine of both paths).
FixedPointScaling scale(const ControllerRealization& r, const FixedPointOptions& o,
                        const Peaks& peaks_in) {
  const StateSpace& K = r.controller;
  const Eigen::Index n = K.nx(), p = K.nu();
  const int F = fraction_bits(o.format);
  FixedPointScaling s{.format = o.format,
                      .fraction_bits = F,
                      .state_bound = peaks_in.state,
                      .output_bound = peaks_in.command,
                      .input_range = peaks_in.measurement,
                      .horizon = peaks_in.horizon};
  s.state_exponent = exponents(s.state_bound, o.headroom);
  s.input_exponent = exponents(s.input_range, 1.0);
  s.output_exponent = exponents(s.output_bound, o.headroom);
  s.state_lsb = lsbs(s.state_exponent, F);
  s.input_lsb = lsbs(s.input_exponent, F);
  s.output_lsb = lsbs(s.output_exponent, F);
  Matrix state_rows(n, n + p), output_rows(K.ny(), n + p);
  state_rows << K.A() - Matrix::Identity(n, n), K.B();
  output_rows << K.C(), K.D();
  Vector source_lsb(n + p);
  source_lsb << s.state_lsb, s.input_lsb;
  const QuantizedRows states =
      quantize_rows(state_rows, source_lsb, s.state_lsb, o.format, "state", K.state_names());
  const QuantizedRows outputs =
      quantize_rows(output_rows, source_lsb, s.output_lsb, o.format, "command", K.output_names());
  s.A = states.integers.leftCols(n);
  s.B = states.integers.rightCols(p);
  s.C = outputs.integers.leftCols(n);
  s.D = outputs.integers.rightCols(p);
  s.state_shift = states.shifts;
  s.output_shift = outputs.shifts;
  // Per step: coefficient errors times the peaks, ½ LSB of y through the exact B and D, ½ LSB of
  // the destination for the rounding of its accumulation; then through time (and the loop).
  Vector peaks(n + p);
  peaks << s.state_bound, s.input_range;
  const Vector y_error = s.input_lsb / 2.0;
  const Vector state_error =
      states.errors.cwiseAbs() * peaks + K.B().cwiseAbs() * y_error + s.state_lsb / 2.0;
  const Vector command_error =
      outputs.errors.cwiseAbs() * peaks + K.D().cwiseAbs() * y_error + s.output_lsb / 2.0;
  s.per_command = peaks_in.command_error * command_error + peaks_in.state_error * state_error;
  s.bound = s.per_command.size() > 0 ? s.per_command.maxCoeff() : 0.0;
  return s;
}

// The closed loop of the plant P (inputs [w; u], outputs y) and the controller K (y → u) with
// two error inputs, v_u added to the commands and v_x to the controller's state update:
// inputs [w; v_u; v_x], states [x_P; x_K], outputs [x_K; u; y]. With M = (I − D_K D_u)⁻¹:
// u = M (D_K C_P x_P + C_K x_K + D_K D_w w + v_u), y = C_P x_P + D_w w + D_u u.
StateSpace closed_loop(const StateSpace& P, const StateSpace& K) {
  const Eigen::Index np = P.nx(), n = K.nx(), m = K.ny(), p = K.nu(), nw = P.nu() - m;
  const Matrix Bw = P.B().leftCols(nw), Bu = P.B().rightCols(m);
  const Matrix Dw = P.D().leftCols(nw), Du = P.D().rightCols(m);
  const Eigen::PartialPivLU<Matrix> lu(Matrix::Identity(m, m) - K.D() * Du);
  require(m == 0 || lu.rcond() > 1e-12,
          "fixed_point_scaling: the loop is algebraic: I - D_K D_u is singular (rcond {:.3g})",
          m == 0 ? 1.0 : lu.rcond());
  Matrix Fu(m, np + n), Gu = Matrix::Zero(m, nw + m + n);
  Fu << K.D() * P.C(), K.C();
  Gu.leftCols(nw + m) << K.D() * Dw, Matrix::Identity(m, m);
  Fu = lu.solve(Fu);
  Gu = lu.solve(Gu);
  Matrix Cy(p, np + n), Dy = Matrix::Zero(p, nw + m + n);
  Cy << P.C(), Matrix::Zero(p, n);
  Dy.leftCols(nw) = Dw;
  Cy += Du * Fu;
  Dy += Du * Gu;
  Matrix A = Matrix::Zero(np + n, np + n), B = Matrix::Zero(np + n, nw + m + n);
  A.topLeftCorner(np, np) = P.A();
  A.bottomRightCorner(n, n) = K.A();
  B.topLeftCorner(np, nw) = Bw;
  B.bottomRightCorner(n, n) = Matrix::Identity(n, n);
  Matrix into(np + n, p + m);  // how y and u enter the states
  into << Matrix::Zero(np, p), Bu, K.B(), Matrix::Zero(n, m);
  Matrix yu_from_x(p + m, np + n), yu_from_in(p + m, nw + m + n);
  yu_from_x << Cy, Fu;
  yu_from_in << Dy, Gu;
  A += into * yu_from_x;
  B += into * yu_from_in;
  Matrix C(n + m + p, np + n), D(n + m + p, nw + m + n);
  C << Matrix::Zero(n, np), Matrix::Identity(n, n), Fu, Cy;
  D << Matrix::Zero(n, nw + m + n), Gu, Dy;
  return StateSpace(A, B, C, D, K.Ts());
}

void check_loop(const StateSpace& P, const StateSpace& K) {
  require(P.is_discrete() && std::abs(P.Ts() - K.Ts()) <= 1e-9 * K.Ts(),
          "fixed_point_scaling: the plant must be sampled at the controller's Ts = {} s, found "
          "Ts = {} s",
          K.Ts(), P.Ts());
  require(P.nu() > K.ny() && P.ny() == K.nu(),
          "fixed_point_scaling: the plant has {} inputs and {} outputs, expected [w; u] with the "
          "controller's {} commands last (at least one exogenous input) and its {} measurements",
          P.nu(), P.ny(), K.ny(), K.nu());
}

}  // namespace

FixedPointScaling fixed_point_scaling(const ControllerRealization& r, const FixedPointOptions& o) {
  check_options(r, o);
  const Eigen::Index p = r.controller.nu();
  const Vector range =
      expand_range(o.input_range.size() == 0 ? Vector(Vector::Ones(p)) : o.input_range, p,
                   "input_range", "measurement");
  check_not_integrating(r);
  return scale(r, o, open_loop_peaks(r.controller, range, o.horizon));
}

ClosedLoopPlant closed_loop_plant(const hardware::HardwareLoop& loop,
                                  const Vector& disturbance_range) {
  require(!loop.setup().sensor.has_value(),
          "fixed_point_scaling: the closed-loop scaling needs a linear loop, this one has a "
          "sensor chain (ADC quantization and noise): scale with the input range instead");
  const LoopSignals& s = loop.signals();
  std::vector<Eigen::Index> inputs = s.disturbances;
  inputs.insert(inputs.end(), s.controls.begin(), s.controls.end());
  const StateSpace measured = subsystem(loop.sampled_plant(), s.measured, inputs);
  return {series(measured, discrete_delay(loop.setup().delay_samples, loop.Ts(),
                                          Eigen::Index(s.measured.size()))),
          disturbance_range};
}

FixedPointScaling fixed_point_scaling(const ControllerRealization& r, const ClosedLoopPlant& loop,
                                      const FixedPointOptions& o) {
  check_options(r, o);
  const StateSpace& K = r.controller;
  check_loop(loop.plant, K);
  require(o.input_range.size() == 0,
          "fixed_point_scaling: the input range is the closed loop's; give the exogenous range");
  const Eigen::Index n = K.nx(), m = K.ny(), p = K.nu(), nw = loop.plant.nu() - m;
  const Vector w = expand_range(loop.exogenous_range, nw, "exogenous_range", "exogenous input");
  // The impulse responses only: modes the loop's inputs cannot excite or its outputs cannot see
  // (a rigid-body mode of the plant the measurements do not observe) removed first.
  const StateSpace T = minreal(closed_loop(loop.plant, K));
  const double radius =
      T.nx() == 0
          ? 0.0
          : eigenvalues(T.A(), "fixed_point_scaling", "closed-loop A").cwiseAbs().maxCoeff();
  require(radius < 1.0,
          "fixed point: the closed loop of the controller and the plant is not stable (largest "
          "|pole| {:.9g} >= 1): its states have no bounded range",
          radius);
  const detail::ImpulseSums sums = detail::impulse_sums(T, o.horizon);
  require_converged(sums, "closed loop");
  const Matrix gain = T.D().cwiseAbs() + sums.gain_l1;  // rows [x_K; u; y], columns [w; v_u; v_x]
  Vector measurement = gain.block(n + m, 0, p, nw) * w;
  // A measurement the exogenous inputs cannot reach keeps the range 1 (any range would do).
  for (double& y : measurement)
    if (!(y > 0.0)) y = 1.0;
  return scale(r, o,
               {gain.topLeftCorner(n, nw) * w, gain.block(n, 0, m, nw) * w, measurement,
                gain.block(n, nw + m, m, n), gain.block(n, nw, m, m), sums.horizon});
}

}  // namespace quell::codegen
