// The LFT of uncertain masses and springs against the model rebuilt at the same values: the
// frequency response of Fu(P, Δ) equals G(jω) = (Cd + jω Cv − ω² Ca)(K(p) − ω² M(p) + jω C)⁻¹ F
// solved directly from the modified matrices (no state space); and every bad input's message.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell/robust/upper_lft.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

// Both sides solve well-conditioned 3×3 (direct) and 6×6 (state space, Hessenberg) systems at
// each frequency; they agree to rounding times the conditioning, far below this.
constexpr double kResponseTolerance = 1e-9;

Matrix chain_stiffness(double k0, double k01, double k12) {
  Matrix K(3, 3);
  K << k0 + k01, -k01, 0.0, -k01, k01 + k12, -k12, 0.0, -k12, k12;
  return K;
}

// Three masses in a chain (ground–0–1–2), Rayleigh damping, a force at DOF 2; outputs the
// position of DOF 2, the velocity of DOF 0 and the acceleration of DOF 1 (so that a mass
// parameter reaches the feedthrough).
struct Chain {
  Matrix M = Vector::Map(std::array<double, 3>{1.0, 2.0, 1.5}.data(), 3).asDiagonal();
  Matrix K = chain_stiffness(100.0, 200.0, 150.0);
  Matrix C = 0.01 * M + 1e-3 * K;
  Matrix F = Vector::Unit(3, 2);
  Matrix Cd = Matrix::Zero(3, 3), Cv = Matrix::Zero(3, 3), Ca = Matrix::Zero(3, 3);
  Chain() {
    Cd(0, 2) = 1.0;
    Cv(1, 0) = 1.0;
    Ca(2, 1) = 1.0;
  }
  SecondOrderSystem system() const {
    SecondOrderSystem s;
    s.M = M.sparseView();
    s.C = C.sparseView();
    s.K = K.sparseView();
    s.F = F;
    s.Cd = Cd;
    s.Cv = Cv;
    s.Ca = Ca;
    s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(3, 1);
    s.input_names = {"f"};
    s.output_names = {"x2", "v0", "a1"};
    return s;
  }
  ComplexMatrix response(const Matrix& Mp, const Matrix& Kp, double w) const {
    const Complex jw(0.0, w);
    const ComplexMatrix dynamic =
        Kp.cast<Complex>() + jw * C.cast<Complex>() + (jw * jw) * Mp.cast<Complex>();
    const ComplexMatrix out =
        Cd.cast<Complex>() + jw * Cv.cast<Complex>() + (jw * jw) * Ca.cast<Complex>();
    return out * dynamic.partialPivLu().solve(F.cast<Complex>());
  }
};

std::vector<AffineParameter> chain_parameters() {
  return {lumped_mass(uncertain_range("payload", 0.0, 0.0, 0.5), {2}, 3),
          lumped_mass(uncertain_range("sensor", 0.2, 0.1, 0.3), {0, 1}, 3),
          spring(uncertain_percent("k12", 200.0, 20.0), 0, 1, 3)};
}

TEST(UncertainModel, LftAtSampledValuesEqualsTheRebuiltModel) {
  const Chain chain;
  const std::vector<AffineParameter> parameters = chain_parameters();
  const UncertainModel model = uncertain_second_order(chain.system(), parameters);
  EXPECT_EQ(to_string(model.blocks()), "-1,0;-2,0;-1,0");  // the ranks of the patterns
  std::vector<std::vector<double>> samples = usample(model, 6, 3);
  samples.push_back({0.0, 0.2, 200.0});  // the nominal
  samples.push_back({0.5, 0.1, 160.0});  // corners of the ranges
  const Vector w = logspace_frequencies(0.5, 100.0, 40);
  for (const std::vector<double>& values : samples) {
    Matrix Mp = chain.M, Kp = chain.K;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double change = values[i] - parameters[i].parameter.nominal;
      (parameters[i].target == AffineTarget::mass ? Mp : Kp) += change * parameters[i].pattern;
    }
    const FrequencyResponse lft = freqresp(instantiate(model, values), w);
    for (Eigen::Index k = 0; k < w.size(); ++k) {
      const ComplexMatrix exact = chain.response(Mp, Kp, w(k));
      EXPECT_LE((lft.response[k] - exact).norm(), kResponseTolerance * exact.norm())
          << "at " << w(k) << " rad/s, payload " << values[0];
    }
  }
}

// An actuator gain (input 1, a force at DOF 0, its gain 0.5–1.6 about 1) beside a payload at
// DOF 2, whose channel sees q̈ and so the gain's channel too; the acceleration output reaches the
// feedthrough. Oracle: the chain rebuilt with that input's column of F scaled by the gain.
TEST(UncertainModel, ActuatorGainIsTheInputsColumnScaled) {
  Chain chain;
  chain.F = Matrix::Zero(3, 2);
  chain.F(2, 0) = 1.0;
  chain.F(0, 1) = 1.0;
  SecondOrderSystem system = chain.system();
  system.base_displacement = system.base_velocity = system.base_acceleration = Matrix::Zero(3, 2);
  system.input_names = {"f", "g"};
  const std::vector<AffineParameter> parameters{
      lumped_mass(uncertain_range("payload", 0.0, 0.0, 0.5), {2}, 3),
      actuator_gain(uncertain_range("gain", 1.0, 0.5, 1.6), 1)};
  const UncertainModel model = uncertain_second_order(system, parameters);
  EXPECT_EQ(to_string(model.blocks()), "-1,0;-1,0");
  std::vector<std::vector<double>> samples = usample(model, 5, 11);
  samples.push_back({0.0, 1.0});
  samples.push_back({0.5, 0.5});
  samples.push_back({0.25, 1.6});
  const Vector w = logspace_frequencies(0.5, 100.0, 40);
  for (const std::vector<double>& values : samples) {
    Chain rebuilt = chain;
    rebuilt.M += values[0] * parameters[0].pattern;
    rebuilt.F.col(1) *= values[1];
    const FrequencyResponse lft = freqresp(instantiate(model, values), w);
    for (Eigen::Index k = 0; k < w.size(); ++k) {
      const ComplexMatrix exact = rebuilt.response(rebuilt.M, rebuilt.K, w(k));
      EXPECT_LE((lft.response[k] - exact).norm(), kResponseTolerance * exact.norm())
          << "at " << w(k) << " rad/s, payload " << values[0] << ", gain " << values[1];
    }
  }
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] {
              uncertain_second_order(system,
                                     {actuator_gain(uncertain_range("g3", 1.0, 0.5, 1.5), 2)});
            }),
            "uncertain_second_order: the actuator gain 'g3' is of input 2 (expected 0..1)");
}

// Oracle: Fu(P, Δ) = P₂₂ + P₂₁ Δ (I − P₁₁ Δ)⁻¹ P₁₂ for a static P (Zhou, Doyle & Glover §10.1).
TEST(UncertainModel, UpperLftOfAGainIsTheFormula) {
  Matrix D(3, 3);
  D << 0.5, 1.0, 2.0, -1.0, 0.25, 3.0, 4.0, -2.0, 1.0;
  Matrix Delta(1, 1);
  Delta << 0.8;
  const StateSpace F = upper_lft(StateSpace::gain(D), Delta);
  const double inner = 0.8 / (1.0 - 0.5 * 0.8);
  Matrix expected =
      D.bottomRightCorner(2, 2) + D.bottomLeftCorner(2, 1) * inner * D.topRightCorner(1, 2);
  EXPECT_LE((F.D() - expected).norm(), 1e-14 * expected.norm());
}

TEST(UncertainModel, BadInputIsOneClearMessage) {
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { uncertain_range("m", 1.0, 2.0, 1.0); }),
            "uncertain parameter 'm': the range [2, 1] is inverted (expected lower < upper)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { uncertain_range("m", 1.0, 1.0, 1.0); }),
            "uncertain parameter 'm': the range [1, 1] is empty (expected lower < upper)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { uncertain_range("m", 3.0, 1.0, 2.0); }),
            "uncertain parameter 'm': the nominal 3 is outside its range [1, 2]");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { uncertain_percent("k", 0.0, 10.0); }),
            "uncertain parameter 'k': the range [0, 0] is empty (expected lower < upper)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [] { lumped_mass(uncertain_range("m", 0.0, 0.0, 1.0), {3}, 3); }),
            "lumped_mass 'm': DOF 3 is not in 0..2");
  const Chain chain;
  const UncertainModel model = uncertain_second_order(chain.system(), chain_parameters());
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] {
              instantiate(model, {0.7, 0.2, 200.0});
            }),
            "instantiate: 'payload' = 0.7 is outside its range [0, 0.5]");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { instantiate(model, {0.1}); }),
            "instantiate: 1 values for 3 uncertain parameters");
  AffineParameter wrong = chain_parameters()[0];
  wrong.pattern = Matrix::Identity(2, 2);
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { uncertain_second_order(chain.system(), {wrong}); }),
            "uncertain_second_order: the pattern of 'payload' is 2x2 (expected 3x3)");
}

}  // namespace
}  // namespace quell
