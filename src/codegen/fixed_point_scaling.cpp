// The fixed-point scaling of fixed_point_scaling.hpp: ℓ1 (peak-gain) scaling of the states and
// outputs (Jackson 1970; Gevers & Li 1993, ch. 3), one Q format per accumulation row chosen from
// the row's ℓ1 norm so that its accumulator cannot overflow, and the first-order error bound of
// the quantized coefficients, the input quantization and the roundings.
#include "quell/codegen/fixed_point_scaling.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "codegen/impulse_sums.hpp"
#include "quell/base/error.hpp"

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

void check(const ControllerRealization& r, const FixedPointOptions& o, const Vector& range) {
  const StateSpace& K = r.controller;
  require(K.is_discrete(), "fixed_point_scaling: the realization must be discrete");
  require(std::isfinite(o.headroom) && o.headroom >= 1.0,
          "fixed_point_scaling: the headroom must be finite and >= 1, found {}", o.headroom);
  require(o.horizon >= 1, "fixed_point_scaling: the horizon must be >= 1 sample, found {}",
          o.horizon);
  require(range.size() == K.nu(),
          "fixed_point_scaling: the input range has {} entries, expected one per measurement ({})",
          range.size(), K.nu());
  for (Eigen::Index l = 0; l < range.size(); ++l)
    require(std::isfinite(range[l]) && range[l] > 0.0,
            "fixed_point_scaling: input_range[{}] must be finite and > 0, found {}", l, range[l]);
  std::vector<std::string> marginal;
  for (std::size_t j = 0; j < r.integrating.size(); ++j)
    if (r.integrating[j]) marginal.push_back(K.state_names()[j]);
  require(marginal.empty(),
          "fixed point: the controller cannot be scaled: the states {} belong to marginal or "
          "unstable modes, whose peak is unbounded (use float32, or a stable controller)",
          fmt::join(marginal, ", "));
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

FixedPointScaling fixed_point_scaling(const ControllerRealization& r, const FixedPointOptions& o) {
  const StateSpace& K = r.controller;
  const Eigen::Index n = K.nx(), p = K.nu();
  const Vector range = o.input_range.size() == 0   ? Vector(Vector::Ones(p))
                       : o.input_range.size() == 1 ? Vector(Vector::Constant(p, o.input_range[0]))
                                                   : o.input_range;
  check(r, o, range);
  const detail::ImpulseSums sums = detail::impulse_sums(K, o.horizon);
  require(sums.converged || n == 0,
          "fixed point: the controller cannot be scaled: its impulse response has not decayed "
          "within {} samples (a pole too close to the unit circle), so the state bounds are "
          "not finite; use float32",
          sums.horizon);
  const int F = fraction_bits(o.format);
  FixedPointScaling s{.format = o.format,
                      .fraction_bits = F,
                      .state_bound = sums.state_l1 * range,
                      .output_bound = (K.D().cwiseAbs() + sums.gain_l1) * range,
                      .input_range = range,
                      .horizon = sums.horizon};
  s.state_exponent = exponents(s.state_bound, o.headroom);
  s.input_exponent = exponents(range, 1.0);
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
  // the destination for the rounding of its accumulation.
  Vector peaks(n + p);
  peaks << s.state_bound, range;
  const Vector y_error = s.input_lsb / 2.0;
  const Vector state_error =
      states.errors.cwiseAbs() * peaks + K.B().cwiseAbs() * y_error + s.state_lsb / 2.0;
  s.per_command = outputs.errors.cwiseAbs() * peaks + K.D().cwiseAbs() * y_error +
                  s.output_lsb / 2.0 + sums.output_l1 * state_error;
  s.bound = s.per_command.size() > 0 ? s.per_command.maxCoeff() : 0.0;
  return s;
}

}  // namespace quell::codegen
