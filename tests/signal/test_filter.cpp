// Tests of filter and filtfilt. Oracles: Octave's filter (with an initial state) and filtfilt
// (signal 1.4.3, stored by data/make_fir1_reference.m); closed forms (the impulse response 0.5^k
// of a one-pole filter); residuals independent of the implementation (from the steady state a
// constant input gives a constant output; filtfilt's output of an in-band sine has zero phase).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/signal/filter.hpp"
#include "reference_data.hpp"

namespace quell {
namespace {

using Eigen::VectorXd;

// The recursions run in the same order as Octave's; differences are rounding, amplified by the
// IIR filter's poles near z = 1 (gain ≤ 10): 1e-12 is the contract.
constexpr double kOctave = 1e-12;

TEST(Filter, AgreesWithOctaveFromAnInitialState) {
  const nlohmann::json ref = testing::read_signal_reference("fir1_octave_reference.json");
  const FilterResult r =
      filter(testing::json_to_vector(ref["iir_b"]), testing::json_to_vector(ref["iir_a"]),
             testing::json_to_vector(ref["x"]), testing::json_to_vector(ref["filter_zi"]));
  EXPECT_TRUE(testing::matrices_near(r.y, testing::json_to_vector(ref["filter_y"]), kOctave));
  EXPECT_TRUE(testing::matrices_near(r.zf, testing::json_to_vector(ref["filter_zf"]), kOctave));
}

TEST(Filter, OnePoleImpulseResponseIsAGeometricSequence) {
  // y(k) = x(k) + 0.5 y(k − 1), scaled by a(0) = 2: y = 0.5·0.5^k for a unit impulse.
  VectorXd x = VectorXd::Zero(20);
  x(0) = 1.0;
  const Eigen::MatrixXd y = filter(VectorXd::Ones(1), (VectorXd(2) << 2.0, -1.0).finished(), x);
  for (Eigen::Index k = 0; k < 20; ++k) EXPECT_DOUBLE_EQ(y(k, 0), 0.5 * std::pow(0.5, k));
}

TEST(Filter, ContinuingFromTheFinalStateEqualsOneRun) {
  const nlohmann::json ref = testing::read_signal_reference("fir1_octave_reference.json");
  const VectorXd b = testing::json_to_vector(ref["iir_b"]),
                 a = testing::json_to_vector(ref["iir_a"]);
  const VectorXd x = testing::json_to_vector(ref["x"]);
  const FilterResult first = filter(b, a, x.head(150), VectorXd());
  const FilterResult second = filter(b, a, x.tail(250), first.zf);
  const Eigen::MatrixXd whole = filter(b, a, x);
  EXPECT_TRUE(testing::matrices_near(second.y, whole.col(0).tail(250), 1e-14));
}

TEST(Filter, SteadyStateGivesAConstantOutputForAConstantInput) {
  const VectorXd b = (VectorXd(3) << 0.2, 0.3, -0.1).finished();
  const VectorXd a = (VectorXd(4) << 1.0, -0.9, 0.2, 0.05).finished();
  const FilterResult r = filter(b, a, VectorXd::Constant(50, 3.0), 3.0 * filter_steady_state(b, a));
  const double dc = 3.0 * b.sum() / a.sum();
  EXPECT_LE((r.y.array() - dc).abs().maxCoeff(), 1e-14);
}

TEST(Filtfilt, AgreesWithOctaveForIirAndFir) {
  const nlohmann::json ref = testing::read_signal_reference("fir1_octave_reference.json");
  const VectorXd x = testing::json_to_vector(ref["x"]);
  const Eigen::MatrixXd iir =
      filtfilt(testing::json_to_vector(ref["iir_b"]), testing::json_to_vector(ref["iir_a"]), x);
  EXPECT_TRUE(
      testing::matrices_near(iir.col(0), testing::json_to_vector(ref["filtfilt_iir"]), kOctave));
  const Eigen::MatrixXd fir = filtfilt(testing::json_to_vector(ref["fir_b"]), VectorXd::Ones(1), x);
  EXPECT_TRUE(
      testing::matrices_near(fir.col(0), testing::json_to_vector(ref["filtfilt_fir"]), kOctave));
}

// Amplitude and phase of the best fit c·sin(ωk) + d·cos(ωk) = r sin(ωk + φ) over the samples.
std::pair<double, double> sine_fit(const VectorXd& y, double omega, Eigen::Index from,
                                   Eigen::Index count) {
  Eigen::MatrixXd basis(count, 2);
  for (Eigen::Index k = 0; k < count; ++k) {
    const double t = omega * static_cast<double>(from + k);
    basis(k, 0) = std::sin(t);
    basis(k, 1) = std::cos(t);
  }
  const Eigen::Vector2d cd = basis.colPivHouseholderQr().solve(y.segment(from, count));
  return {std::hypot(cd(0), cd(1)), std::atan2(cd(1), cd(0))};
}

TEST(Filtfilt, HasZeroPhaseOnAnInBandSine) {
  // A 4th-order Butterworth lowpass at 0.2 (from the Octave reference) lags an in-band sine by
  // about 0.6 rad; forward-backward filtering must cancel the phase exactly (away from the ends,
  // where the transient of the reflection has decayed).
  const nlohmann::json ref = testing::read_signal_reference("fir1_octave_reference.json");
  const VectorXd b = testing::json_to_vector(ref["iir_b"]),
                 a = testing::json_to_vector(ref["iir_a"]);
  const double omega = 2.0 * std::numbers::pi * 0.02;  // 0.04 of Nyquist
  VectorXd x(2000);
  for (Eigen::Index k = 0; k < x.size(); ++k) x(k) = std::sin(omega * static_cast<double>(k) + 0.7);
  const auto [r_in, phase_in] = sine_fit(x, omega, 500, 1000);
  const auto [r_out, phase_out] = sine_fit(filtfilt(b, a, x).col(0), omega, 500, 1000);
  const auto [r_fwd, phase_fwd] = sine_fit(filter(b, a, x).col(0), omega, 500, 1000);
  EXPECT_GT(std::abs(phase_fwd - phase_in), 0.1);  // the one-way filter does shift the phase
  EXPECT_NEAR(phase_out, phase_in, 1e-9);
  EXPECT_NEAR(r_out / r_in, r_fwd * r_fwd / (r_in * r_in), 1e-9);  // |H|² of the one-way gain
}

TEST(Filter, BadInputsThrow) {
  const VectorXd x = VectorXd::Ones(10);
  EXPECT_THROW(filter(VectorXd(), VectorXd::Ones(1), x), InvalidArgument);
  EXPECT_THROW(filter(VectorXd::Ones(2), VectorXd::Zero(2), x), InvalidArgument);
  EXPECT_THROW(filter(VectorXd::Ones(3), VectorXd::Ones(1), x, VectorXd::Zero(1)), InvalidArgument);
  VectorXd nan = x;
  nan(2) = std::nan("");
  EXPECT_THROW(filter(VectorXd::Ones(2), VectorXd::Ones(1), nan), InvalidArgument);
  // filtfilt needs more than 3(n − 1) = 9 samples for n = 4
  EXPECT_THROW(filtfilt(VectorXd::Ones(4), VectorXd::Ones(1), VectorXd::Ones(9)), InvalidArgument);
  EXPECT_NO_THROW(filtfilt(VectorXd::Ones(4), VectorXd::Ones(1), x));
  // A pole at z = 2: the step response 2^k overflows within 1100 samples.
  EXPECT_THROW(
      filter(VectorXd::Ones(1), (VectorXd(2) << 1.0, -2.0).finished(), VectorXd::Ones(1100)),
      NumericalError);
}

}  // namespace
}  // namespace quell
