// Worst-case gain against closed forms and sampling. Oracles: (1) a mass on an uncertain spring
// under velocity feedback, d → x: the compliance peak 1/√(c²k/m − c⁴/4m²) falls with k, so the
// worst case is the range's lower end; (2) two equal masses on springs k₁ (fixed) and k₂
// (uncertain), driven by one force and measured by v₁ + v₂ under velocity feedback g: with
// Vᵢ = jω/(kᵢ − mω² + jcω), Re(1/G) ≥ c/2 for G = V₁ + V₂ (Re Vᵢ = c|Vᵢ|², |V₁ + V₂|² ≤
// 2(|V₁|² + |V₂|²)), so |G/(1 + gG)| ≤ 2/(c + 2g), equal only at k₂ = k₁, ω = √(k₁/m): an
// interior worst case; (3) seeded samples in the box never exceed the upper bound.
#include <gtest/gtest.h>

#include <cmath>

#include "quell/analysis/norms.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell/robust/wcgain.hpp"
#include "series_spring_chain.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

// The lower bound is an H∞ norm at the worst values: the search finds the closed-form point to
// its line-search tolerance (1e-6 in δ), and the gain is quadratic around it.
constexpr double kWorstGainTolerance = 1e-8;
constexpr double kWorstValueTolerance = 1e-4;  // the maximizer itself: the square root of that
// The upper bound is skewed μ's D/G bound (AB13MD, mixed real/complex: not exact) bisected to
// 1e-4; it must lie above the worst case and, for these one-parameter loops, close to it.
constexpr double kUpperSlack = 0.05;
// With two real scalars and the complex performance block the D/G bound is further from μ
// (measured: upper/lower = 1.069, the lower bound at a vertex no sample exceeds).
constexpr double kTwoParameterGap = 0.1;
// A sample's H∞ norm (tolerance 1e-10) may exceed the worst case by rounding only.
constexpr double kSampleRounding = 1e-9;

// Rows [e; y] = [x; v] or [v; v] and inputs [d; u] with the same force: the disturbance enters
// where the controller acts.
SecondOrderSystem masses(const Matrix& M, const Matrix& C, const Matrix& K, const Vector& force,
                         const Matrix& Cd, const Matrix& Cv) {
  SecondOrderSystem s;
  s.M = M.sparseView();
  s.C = C.sparseView();
  s.K = K.sparseView();
  s.F = Matrix(force.size(), 2);
  s.F << force, force;
  s.Cd = Cd;
  s.Cv = Cv;
  s.Ca = Matrix::Zero(Cd.rows(), Cd.cols());
  s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(Cd.rows(), 2);
  s.input_names = {"d", "u"};
  s.output_names = {"e", "y"};
  return s;
}

double hinf(const StateSpace& sys) { return norm_hinf(sys, 1e-10).value; }

// d → e of the plant at `values` under u = −K y, closed directly (quell::feedback).
StateSpace loop_at(const UncertainModel& plant, const std::vector<double>& values,
                   const StateSpace& K) {
  return subsystem(feedback(instantiate(plant, values), K, {1}, {1}), std::vector<Index>{0},
                   std::vector<Index>{0});
}

TEST(Wcgain, SpringMassWorstCaseIsTheSoftEndOfTheRange) {
  const double m = 1.0, c = 0.2, g = 0.3, c_total = c + g;
  const UncertainParameter k = uncertain_range("k", 100.0, 50.0, 150.0);
  const SecondOrderSystem s = masses(Matrix::Constant(1, 1, m), Matrix::Constant(1, 1, c),
                                     Matrix::Constant(1, 1, k.nominal), Vector::Ones(1),
                                     Matrix::Identity(2, 1), Vector::Unit(2, 1));
  const UncertainModel plant = uncertain_second_order(s, {spring(k, 0, -1, 1)});
  const StateSpace K = StateSpace::gain(Matrix::Constant(1, 1, g));
  const WorstCaseGain r = wcgain(plant, K);
  const auto peak = [&](double stiffness) {
    return 1.0 /
           std::sqrt(c_total * c_total * stiffness / m - std::pow(c_total, 4) / (4.0 * m * m));
  };
  ASSERT_EQ(r.worst.size(), 1u);
  EXPECT_NEAR(r.worst[0], k.lower, kWorstValueTolerance * k.lower);
  EXPECT_NEAR(r.lower / peak(k.lower), 1.0, kWorstGainTolerance);
  EXPECT_NEAR(r.lower_frequency, std::sqrt(k.lower / m - c_total * c_total / (2 * m * m)), 1e-3);
  EXPECT_NEAR(r.nominal / peak(k.nominal), 1.0, kWorstGainTolerance);
  EXPECT_GE(r.upper, r.lower);
  EXPECT_LE(r.upper, r.lower * (1.0 + kUpperSlack));
  // The Bode data: the worst loop's σ̄ is the closed-form compliance at k = 50.
  ASSERT_EQ(r.frequency.size(), r.worst_sigma.size());
  for (Eigen::Index i = 0; i < r.frequency.size(); ++i) {
    const double w = r.frequency(i);
    const double exact = 1.0 / std::hypot(k.lower - m * w * w, c_total * w);
    EXPECT_NEAR(r.worst_sigma(i) / exact, 1.0, 1e-9) << w;
    EXPECT_LE(r.worst_sigma(i), r.upper_sigma(i) * (1.0 + 1e-9)) << w;
    EXPECT_LE(r.nominal_sigma(i), r.upper_sigma(i) * (1.0 + 1e-9)) << w;
  }
}

TEST(Wcgain, TwoResonatorsWorstCaseIsTheirCoincidence) {
  const double m = 1.0, c = 0.1, g = 0.2, k1 = 100.0;
  const UncertainParameter k2 = uncertain_range("k2", 80.0, 60.0, 160.0);
  Matrix K = Matrix::Zero(2, 2);
  K.diagonal() << k1, k2.nominal;
  const Matrix velocity_sum = Matrix::Ones(2, 2);  // e = y = v₁ + v₂
  const SecondOrderSystem s = masses(m * Matrix::Identity(2, 2), c * Matrix::Identity(2, 2), K,
                                     Vector::Ones(2), Matrix::Zero(2, 2), velocity_sum);
  const UncertainModel plant = uncertain_second_order(s, {spring(k2, 1, -1, 2)});
  const StateSpace controller = StateSpace::gain(Matrix::Constant(1, 1, g));
  const WorstCaseGain r = wcgain(plant, controller);
  const double exact = 2.0 / (c + 2.0 * g);
  ASSERT_EQ(r.worst.size(), 1u);
  EXPECT_NEAR(r.worst[0], k1, kWorstValueTolerance * k1);
  EXPECT_NEAR(r.lower / exact, 1.0, kWorstGainTolerance);
  EXPECT_NEAR(r.lower_frequency, std::sqrt(k1 / m), 1e-3);
  EXPECT_LT(r.nominal, r.lower);
  EXPECT_GE(r.upper, r.lower);
  EXPECT_LE(r.upper, r.lower * (1.0 + kUpperSlack));
  // Second oracle: the gains of seeded samples stay below the closed form and the upper bound.
  for (const std::vector<double>& values : usample(plant, 100, 3)) {
    const double gain = hinf(loop_at(plant, values, controller));
    EXPECT_LE(gain, exact * (1.0 + kSampleRounding)) << values[0];
    EXPECT_LE(gain, r.upper) << values[0];
  }
}

// Two parameters (a spring and a lumped mass) of the series-spring chain under position
// feedback: no closed form, so the oracles are lower ≤ upper, the lower bound recomputed from the
// plant at the worst values, and 400 samples never above either bound.
TEST(Wcgain, TwoParameterChainIsBracketedBySamples) {
  SecondOrderSystem s = testing::series_spring_chain(100.0);
  s.F = Matrix(3, 2);
  s.F << Vector::Unit(3, 2), Vector::Unit(3, 2);
  s.Cd = Matrix(2, 3);
  s.Cd << Vector::Unit(3, 2).transpose(), Vector::Unit(3, 2).transpose();
  s.Cv = s.Ca = Matrix::Zero(2, 3);
  s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(2, 2);
  s.input_names = {"d", "u"};
  s.output_names = {"e", "y"};
  const UncertainModel plant =
      uncertain_second_order(s, {spring(uncertain_range("k0", 100.0, 50.0, 150.0), 0, -1, 3),
                                 lumped_mass(uncertain_range("m1", 1.0, 0.5, 1.5), {1}, 3)});
  const StateSpace K = StateSpace::gain(Matrix::Constant(1, 1, 10.0));
  const WorstCaseGain r = wcgain(plant, K);
  ASSERT_EQ(r.worst.size(), 2u);
  EXPECT_NEAR(hinf(loop_at(plant, r.worst, K)) / r.lower, 1.0, 1e-9);
  EXPECT_GE(r.lower, r.nominal);
  EXPECT_GE(r.upper, r.lower);
  EXPECT_LT(r.gap(), 1.0 + kTwoParameterGap);
  for (const std::vector<double>& values : usample(plant, 400, 11)) {
    const double gain = hinf(loop_at(plant, values, K));
    EXPECT_LE(gain, r.upper) << values[0] << ", " << values[1];
    EXPECT_LE(gain, r.lower * (1.0 + kSampleRounding)) << values[0] << ", " << values[1];
  }
}

TEST(Wcgain, BadInputIsOneClearMessage) {
  const UncertainModel plant =
      uncertain_second_order(testing::series_spring_chain(100.0),
                             {spring(uncertain_range("k0", 100.0, 50.0, 150.0), 0, -1, 3)});
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { wcgain(plant, StateSpace::gain(Matrix::Constant(1, 1, 1.0))); }),
            "wcgain: K has 1 inputs and 1 outputs, the plant 1 outputs and 1 inputs (expected K: "
            "the last y -> the last u, leaving at least one input d and one output e for the "
            "channel)");
  const StateSpace none = StateSpace::gain(Matrix::Zero(0, 0));
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { wcgain(plant, none, {.gain_tolerance = 0.0}); }),
            "wcgain: gain_tolerance is 0 (expected in (0, 1))");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] {
              Vector w(2);
              w << 2.0, 1.0;
              wcgain(plant, none, {.frequencies = w});
            }),
            "wcgain: frequencies must be ascending, w[1] = 1 after w[0] = 2");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { wcgain(plant, none, {.peaks = -1}); }),
            "wcgain: peaks is -1 (expected ≥ 0)");
}

}  // namespace
}  // namespace quell
