// Tests of the model comparison (thesis eq. 3-47) and of linear resampling. Oracles: a model
// compared with its own response has RMS 0; a model with twice the gain differs by exactly the
// reference itself (RMS computed directly); linear signals are resampled exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "quell/base/error.hpp"
#include "quell/signal/rms.hpp"
#include "quell/simulation/compare_models.hpp"

namespace quell {
namespace {

StateSpace mode(double gain) {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -400, -0.8;
  B << 0, gain;
  C << 1, 0;
  return StateSpace(A, B, C).with_output_names({"tip"}).with_input_names({"f"});
}

TimeSeries input() {
  const Vector t = Vector::LinSpaced(501, 0.0, 0.5);
  Matrix u(t.size(), 1);
  for (Eigen::Index k = 0; k < t.size(); ++k) u(k, 0) = std::sin(40 * t(k)) * (t(k) < 0.2);
  return TimeSeries(t, u, std::vector<std::string>{"f"});
}

TEST(CompareModels, RmsOfEachModelAgainstTheReference) {
  const TimeSeries u = input();
  const TimeSeries ref = lsim(mode(1.0), u, {.hold = InputHold::foh});
  const ModelComparison c = compare_models(ref, {mode(1.0), mode(2.0), mode(3.0)}, u, "tip");
  const double r = rms(ref.values().col(0));
  EXPECT_NEAR(c.rms(0), 0.0, 1e-15 * r);
  EXPECT_NEAR(c.rms(1), r, 1e-12 * r);  // 2y − y = y
  EXPECT_NEAR(c.rms(2), 2 * r, 1e-12 * r);
  EXPECT_NEAR(c.normalized_rms(1), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(c.normalized_rms(2), 1.0);
}

TEST(CompareModels, ReferenceOnACoarserGridIsMatchedAtItsSamples) {
  // The thesis's cantilever reference is at 5e-3 s, the models at 5e-4 s.
  const TimeSeries u = input();
  const TimeSeries fine = lsim(mode(1.0), u, {.hold = InputHold::foh});
  const Eigen::Index n = fine.samples() / 10 + 1;
  Vector t(n);
  Matrix y(n, 1);
  for (Eigen::Index k = 0; k < n; ++k) {
    t(k) = fine.t()(10 * k);
    y(k, 0) = fine.values()(10 * k, 0);
  }
  const ModelComparison c = compare_models(TimeSeries(t, y, std::vector<std::string>{"tip"}),
                                           {mode(1.0), mode(1.5)}, u, "tip");
  EXPECT_NEAR(c.rms(0), 0.0, 1e-14);
  EXPECT_GT(c.rms(1), 0.0);
}

TEST(CompareModels, InputsAreMatchedByName) {
  const StateSpace two =
      StateSpace(Matrix::Constant(1, 1, -1.0), Matrix::Ones(1, 2), Matrix::Ones(1, 1))
          .with_input_names({"a", "b"});
  const Vector t = Vector::LinSpaced(3, 0.0, 1.0);
  Matrix u(3, 2);
  u << 1, 10, 2, 20, 3, 30;
  const TimeSeries reordered =
      channels_as(TimeSeries(t, u, std::vector<std::string>{"b", "a"}), two.input_names());
  EXPECT_EQ(reordered.values()(2, 0), 30.0);  // column "a" is the file's second
  EXPECT_EQ(reordered.values()(2, 1), 3.0);
  EXPECT_THROW(
      channels_as(TimeSeries(t, u.leftCols(1), std::vector<std::string>{"a"}), two.input_names()),
      InvalidArgument);
}

TEST(CompareModels, BadOutputOrGridThrows) {
  const TimeSeries u = input();
  const TimeSeries ref = lsim(mode(1.0), u, {.hold = InputHold::foh});
  EXPECT_THROW(compare_models(ref, {mode(1.0)}, u, "elbow"), InvalidArgument);
  EXPECT_THROW(compare_models(ref, {}, u, "tip"), InvalidArgument);
  const Vector late = Vector::LinSpaced(3, 0.4, 0.9);  // beyond the input's 0.5 s
  const TimeSeries late_ref(late, Matrix::Zero(3, 1), std::vector<std::string>{"tip"});
  EXPECT_THROW(compare_models(late_ref, {mode(1.0)}, u, "tip"), InvalidArgument);
}

TEST(Resample, LinearSignalsAreReproducedExactly) {
  const Vector t = Vector::LinSpaced(11, 0.0, 1.0);
  const TimeSeries s(t, (3.0 * t.array() + 1.0).matrix(), "x");
  const Vector q = Vector::LinSpaced(7, 0.05, 0.95);
  const TimeSeries r = resample(s, q);
  for (Eigen::Index k = 0; k < q.size(); ++k) EXPECT_NEAR(r.values()(k, 0), 3 * q(k) + 1, 1e-14);
  EXPECT_THROW(resample(s, Vector::Constant(1, 1.5)), InvalidArgument);
}

}  // namespace
}  // namespace quell
