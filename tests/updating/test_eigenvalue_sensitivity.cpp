// Eigenvalue sensitivities (quell/updating/eigenvalue_sensitivity.hpp, Fox and Kapoor 1968).
// Oracles: central finite differences of the eigenvalues of two modal solves (relative 1e-6),
// and the closed form of a cantilever, fᵢ ∝ √(EI/ρA): ∂ln f/∂ln E = 1/2, ∂ln f/∂ln ρ = −1/2
// exactly (K is linear and homogeneous in E, M in ρ, so λ ∝ E/ρ holds for the discrete model too).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numeric>

#include "quell/base/error.hpp"
#include "quell/updating/eigenvalue_sensitivity.hpp"
#include "quell_test/parameter_structures.hpp"
#include "quell_test/structures.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using quell::testing::thrown_message;
using ::testing::HasSubstr;

// Rounding of the derivative of an affine parameter from two assemblies p/2 apart: ε of the
// matrix, amplified by λ_max/λᵢ (≈ 10⁶ for the first mode) in φᵀ∆Kφ. The modes come from the
// shift-invert Lanczos solve: the dense one's lowest eigenvalues are accurate to ε·λ_max only
// (3e-10 of λ₁ here), and the formula is first order in an error of φ.
constexpr double kClosedFormTolerance = 1e-10;
// The finite-difference oracle: central differences at relative steps h = 1e-3 and 2h,
// Richardson-extrapolated (truncation O(h⁴)), compared to 1e-6 relative — plus the oracle's own
// floor: the Lanczos eigenvalues are accurate to about 1e-11 relative (measured: 2e-11 for this
// frame's first mode), which the difference turns into kSolveAccuracy·λ/(2h), dominant for a
// mode the parameter hardly moves (the tip-spring mode and the steel's ρ: ∂ln λ/∂ln ρ = 1e-4).
constexpr double kDifferenceStep = 1e-3;
constexpr double kDifferenceTolerance = 1e-6;
constexpr double kSolveAccuracy = 1e-10;

ModalSolution solve(const fem::Structure& s, Eigen::Index modes) {
  return modal_analysis(fem::assemble(s), {.modes = modes});
}

// The oracle's solve: shift-invert Lanczos to a tight tolerance.
ModalSolution accurate_solve(const fem::Structure& s, Eigen::Index modes) {
  return modal_analysis(fem::assemble(s),
                        {.modes = modes, .method = EigenMethod::sparse, .tolerance = 1e-14});
}

// Eigenvalues of s with p at `value`.
Vector eigenvalues_at(fem::Structure s, const fem::StructureParameter& p, double value,
                      Eigen::Index modes) {
  fem::set_parameter_value(s, p, value);
  return accurate_solve(s, modes).omega.array().square();
}

// dλ/dp by central differences at steps h and 2h (h = kDifferenceStep·p), Richardson-extrapolated.
Vector eigenvalue_difference(const fem::Structure& s, const fem::StructureParameter& p,
                             Eigen::Index modes) {
  const double value = fem::parameter_value(s, p), h = kDifferenceStep * value;
  auto central = [&](double step) -> Vector {
    return (eigenvalues_at(s, p, value + step, modes) - eigenvalues_at(s, p, value - step, modes)) /
           (2.0 * step);
  };
  return (4.0 * central(h) - central(2.0 * h)) / 3.0;
}

TEST(EigenvalueSensitivity, CantileverLogDerivativesAreOneHalf) {
  // Oracle: fᵢ ∝ √(E/ρ) for every mode (bending and axial): ∂ln f/∂ln E = 1/2, ∂ln f/∂ln ρ = −1/2.
  const fem::Structure s = fem::parse_structure(testing::cantilever_yaml(12));
  const ModalSolution solution = accurate_solve(s, 8);
  const std::vector<fem::StructureParameter> p = {
      fem::parse_structure_parameter(s, "materials.steel.E"),
      fem::parse_structure_parameter(s, "materials.steel.rho")};
  std::vector<int> modes(8);
  std::iota(modes.begin(), modes.end(), 0);
  const ModeSensitivities d = mode_sensitivities(s, solution, modes, p);
  for (int i = 0; i < 8; ++i) {
    const double f = solution.omega(i) / (2.0 * std::numbers::pi);
    EXPECT_NEAR(d.frequency(i, 0) * 2.0e11 / f, 0.5, kClosedFormTolerance) << "mode " << i;
    EXPECT_NEAR(d.frequency(i, 1) * 7850.0 / f, -0.5, kClosedFormTolerance) << "mode " << i;
    EXPECT_NEAR(d.eigenvalue(i, 0) * 2.0e11 / solution.omega(i) / solution.omega(i), 1.0,
                kClosedFormTolerance);
  }
}

TEST(EigenvalueSensitivity, EqualsFiniteDifferencesOfTheEigenvalues) {
  // Oracle: central differences of the eigenvalues, for a parameter of every kind.
  const fem::Structure s = fem::parse_structure(testing::kParameterFrame);
  constexpr Eigen::Index kModes = 6;
  const ModalSolution solution = accurate_solve(s, kModes);
  std::vector<int> modes(kModes);
  std::iota(modes.begin(), modes.end(), 0);
  for (const char* path :
       {"materials.alu.E", "materials.steel.rho", "sections.bar.Iy", "sections.upper.A",
        "joints.j2.stiffness", "springs[0].stiffness", "masses[0].mass", "masses[0].inertia"}) {
    const fem::StructureParameter p = fem::parse_structure_parameter(s, path);
    const Vector analytic = mode_sensitivities(s, solution, modes, {&p, 1}).eigenvalue.col(0);
    const Vector difference = eigenvalue_difference(s, p, kModes);
    const double h = kDifferenceStep * fem::parameter_value(s, p);
    for (Eigen::Index i = 0; i < kModes; ++i) {
      const double floor = kSolveAccuracy * solution.omega(i) * solution.omega(i) / (2.0 * h);
      EXPECT_NEAR(analytic(i), difference(i),
                  kDifferenceTolerance * std::abs(difference(i)) + floor)
          << path << ", mode " << i;
    }
  }
}

TEST(EigenvalueSensitivity, TimoshenkoLinksByTheCentralDifference) {
  // Oracle: finite differences as above; the matrices are not affine in E here (Φ ∝ E/G), the
  // central difference of the assemblies (relative step 1e-3) is accurate to O(1e-6).
  constexpr double kTimoshenkoTolerance = 1e-5;
  std::string text = testing::cantilever_yaml(12);
  text.replace(text.find("elements: 12}"), 13, "elements: 12, theory: timoshenko}");
  const fem::Structure s = fem::parse_structure(text);
  const fem::StructureParameter p = fem::parse_structure_parameter(s, "materials.steel.E");
  ASSERT_FALSE(fem::is_affine(s, p));
  const std::vector<int> modes = {0, 1, 2, 3};
  const Vector analytic =
      mode_sensitivities(s, accurate_solve(s, 4), modes, {&p, 1}).eigenvalue.col(0);
  const Vector difference = eigenvalue_difference(s, p, 4);
  for (Eigen::Index i = 0; i < 4; ++i)
    EXPECT_NEAR(analytic(i), difference(i), kTimoshenkoTolerance * std::abs(difference(i)));
}

TEST(EigenvalueSensitivity, AZeroMassTakesTheGivenStepForward) {
  // Oracle: finite differences of the solves at 0 and 1e-3 kg (M is affine in the mass, so the
  // forward difference of the assemblies is exact; the solves' difference is first order).
  std::string text = testing::kParameterFrame;
  text.replace(text.find("mass: 0.5"), 9, "mass: 0");
  const fem::Structure s = fem::parse_structure(text);
  const fem::StructureParameter p = fem::parse_structure_parameter(s, "masses[0].mass");
  const std::vector<int> modes = {0, 1, 2};
  const double step = 1e-6;
  const std::vector<double> steps = {step};
  const Vector analytic =
      mode_sensitivities(s, solve(s, 3), modes, {&p, 1}, steps).eigenvalue.col(0);
  fem::Structure heavier = s;
  fem::set_parameter_value(heavier, p, step);
  const Vector difference =
      (solve(heavier, 3).omega.array().square() - solve(s, 3).omega.array().square()) / step;
  constexpr double kForwardTolerance = 1e-4;  // first-order difference of the solves, h = 1e-6 kg
  for (Eigen::Index i = 0; i < 3; ++i)
    EXPECT_NEAR(analytic(i), difference(i), kForwardTolerance * std::abs(difference(i)));
  EXPECT_THAT(thrown_message<InvalidArgument>([&] { system_matrix_derivative(s, p); }),
              HasSubstr("the value is 0, so the step must be given"));
}

TEST(EigenvalueSensitivity, BadInputNamesWhatIsWrong) {
  std::string text = testing::kParameterFrame;
  text.replace(text.find("stiffness: 150"), 14, "stiffness: 0");
  const fem::Structure free_hinge = fem::parse_structure(text);
  const auto hinge = fem::parse_structure_parameter(free_hinge, "joints.j2.stiffness");
  EXPECT_THAT(thrown_message<InvalidArgument>([&] { system_matrix_derivative(free_hinge, hinge); }),
              HasSubstr("a joint stiffness of 0 is a free hinge"));
  const fem::Structure s = fem::parse_structure(testing::kParameterFrame);
  const ModalSolution solution = solve(s, 3);
  const auto E = fem::parse_structure_parameter(s, "materials.alu.E");
  const std::vector<int> outside = {3};
  EXPECT_THAT(thrown_message<InvalidArgument>([&] {
                mode_sensitivities(s, solution, outside, {&E, 1});
              }),
              HasSubstr("mode index 3 outside the solution's 3 modes"));
  const std::vector<double> two_steps = {1.0, 2.0};
  const std::vector<int> first = {0};
  EXPECT_THAT(thrown_message<InvalidArgument>([&] {
                mode_sensitivities(s, solution, first, {&E, 1}, two_steps);
              }),
              HasSubstr("2 steps for 1 parameters"));
  EXPECT_THAT(thrown_message<InvalidArgument>([&] { system_matrix_derivative(s, E, -1.0); }),
              HasSubstr("step must be >= 0, got -1"));
}

}  // namespace
}  // namespace quell
