// Model updating (quell/updating/model_updating.hpp). Oracles: known parameters of a synthetic
// structure recovered from its own frequencies; with seeded frequency noise, the parameter error
// within the first-order bound ‖Δx‖ ≤ ‖ε‖/σ_min of the scaled sensitivity matrix; the closed
// form of identifiability (E and ρ of a uniform beam enter only as E/ρ: the direction (1, 1) of
// (ln E, ln ρ) has σ = 0; a 2d section's J does not enter at all).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <thread>

#include "quell/base/error.hpp"
#include "quell/modal/modal_assurance.hpp"
#include "quell/updating/model_updating.hpp"
#include "quell_test/parameter_structures.hpp"
#include "quell_test/structures.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using quell::testing::thrown_message;
using ::testing::HasSubstr;

// Recovery without noise: the residuals vanish at the true parameters and LM converges
// quadratically there; Ceres stops at |Δcost|/cost < 1e-14, leaving ≪ 1e-6 in the parameters.
constexpr double kRecoveryTolerance = 1e-6;
// The cost at the recovered parameters: the dense solve's frequencies are accurate to
// ε·λ_max/λ₁ ≈ 1e-10 (relative), so ½Σr² ≈ 1e-19 is as close to 0 as they allow.
constexpr double kZeroCost = 1e-16;
// The noise bound is first order in δ = 0.5 %: the second-order terms add O(δ) = 0.5 % of it;
// 5 % margin.
constexpr double kBoundMargin = 1.05;

std::vector<ParameterBounds> bounds(const fem::Structure& s,
                                    const std::vector<std::tuple<const char*, double, double>>& b) {
  std::vector<ParameterBounds> result;
  for (const auto& [path, lower, upper] : b)
    result.push_back({fem::parse_structure_parameter(s, path), lower, upper});
  return result;
}

// The first `count` flexible frequencies of s as targets (pairing order).
UpdateTargets frequencies_of(const fem::Structure& s, int count) {
  const fem::FeModel fe = fem::assemble(s);
  const ModalSolution modes = modal_analysis(fe, {.modes = fe.rigid_modes.cols() + count});
  UpdateTargets t;
  for (int i = 0; i < count; ++i)
    t.targets.push_back(
        {.frequency = modes.omega(fe.rigid_modes.cols() + i) / (2.0 * std::numbers::pi)});
  return t;
}

// The frame with its parameters moved away from the truth.
fem::Structure perturbed(fem::Structure s, const std::vector<ParameterBounds>& b,
                         const std::vector<double>& factors) {
  for (std::size_t j = 0; j < b.size(); ++j)
    fem::set_parameter_value(s, b[j].parameter,
                             factors[j] * fem::parameter_value(s, b[j].parameter));
  return s;
}

TEST(ModelUpdating, RecoversKnownParametersFromTheirFrequencies) {
  // Oracle: the true values of the structure whose frequencies are the targets.
  const fem::Structure truth = fem::parse_structure(testing::kParameterFrame);
  const std::vector<ParameterBounds> b = bounds(truth, {{"materials.alu.E", 1e10, 3e11},
                                                        {"joints.j2.stiffness", 10.0, 2000.0},
                                                        {"masses[0].mass", 0.0, 5.0}});
  const UpdateTargets targets = frequencies_of(truth, 6);
  const UpdateResult r = update_structure(perturbed(truth, b, {1.3, 0.6, 1.5}), b, targets);
  ASSERT_TRUE(r.converged) << r.stop_reason;
  for (std::size_t j = 0; j < b.size(); ++j) {
    const double expected = fem::parameter_value(truth, b[j].parameter);
    EXPECT_NEAR(r.parameters[j].fitted, expected, kRecoveryTolerance * expected)
        << b[j].parameter.path;
    EXPECT_EQ(fem::parameter_value(r.structure, b[j].parameter), r.parameters[j].fitted);
  }
  for (const TargetFit& t : r.targets) EXPECT_LT(std::abs(t.error()), kRecoveryTolerance);
  EXPECT_TRUE(r.parameters[0].log_scaled);
  EXPECT_FALSE(r.parameters[2].log_scaled);  // a lower bound of 0: x = p/(hi − lo)
  EXPECT_GT(r.initial_cost, 1e-3);
  EXPECT_LT(r.final_cost, kZeroCost);
  EXPECT_GT(r.iterations, 0);
}

TEST(ModelUpdating, NoisyTargetsStayWithinTheSensitivityBound) {
  // Oracle: f̃ᵢ = fᵢ(p*)(1 + δᵢ), δᵢ uniform in ±0.5 % (seeded); the fit's scaled parameter error
  // is within ‖ε‖₂/σ_min with εᵢ = δᵢ/(1 + δᵢ), the residual change the noise makes at p*.
  const fem::Structure truth = fem::parse_structure(testing::kParameterFrame);
  const std::vector<ParameterBounds> b =
      bounds(truth, {{"materials.alu.E", 1e10, 3e11}, {"joints.j2.stiffness", 10.0, 2000.0}});
  UpdateTargets targets = frequencies_of(truth, 6);
  std::mt19937 random(20);
  std::uniform_real_distribution<double> noise(-0.005, 0.005);
  Vector epsilon(6);
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double delta = noise(random);
    targets.targets[std::size_t(i)].frequency *= 1.0 + delta;
    epsilon(i) = delta / (1.0 + delta);
  }
  const UpdateResult r = update_structure(perturbed(truth, b, {1.2, 0.8}), b, targets);
  ASSERT_TRUE(r.converged) << r.stop_reason;
  Vector dx(2);
  for (Eigen::Index j = 0; j < 2; ++j)
    dx(j) = std::log(r.parameters[std::size_t(j)].fitted /
                     fem::parameter_value(truth, b[std::size_t(j)].parameter));
  const double bound = epsilon.norm() / r.singular_values.minCoeff();
  EXPECT_LE(dx.norm(), kBoundMargin * bound);
  EXPECT_GT(dx.norm(), 0.0);
}

TEST(ModelUpdating, UndeterminedCombinationsHaveZeroSingularValues) {
  // Oracle: a uniform cantilever's frequencies depend on E/ρ only, so S·(1, 1) = 0 in (ln E, ln ρ);
  // in 2d the torsion constant J enters no matrix, so its column is exactly 0.
  const fem::Structure beam = fem::parse_structure(testing::cantilever_yaml(12));
  const std::vector<ParameterBounds> b = bounds(beam, {{"materials.steel.E", 1e11, 3e11},
                                                       {"materials.steel.rho", 5000, 10000},
                                                       {"sections.bar.J", 1e-10, 1e-8}});
  UpdateTargets targets = frequencies_of(beam, 4);
  for (FrequencyTarget& t : targets.targets) t.frequency *= 1.01;
  const UpdateResult r = update_structure(beam, b, targets);
  constexpr double kNullTolerance = 1e-9;  // relative to σ_max: rounding of the sensitivities
  ASSERT_EQ(r.singular_values.size(), 3);
  EXPECT_GT(r.singular_values(0), 0.5);
  EXPECT_LT(r.singular_values(1), kNullTolerance * r.singular_values(0));
  EXPECT_EQ(r.singular_values(2), 0.0);
  EXPECT_EQ(r.sensitivity.col(2).norm(), 0.0);
  // The two null directions span (1, 1, 0)/√2 and (0, 0, 1).
  const Matrix null = r.directions.rightCols(2);
  const Vector e_rho = (Vector(3) << 1.0, 1.0, 0.0).finished() / std::sqrt(2.0);
  EXPECT_NEAR((null * null.transpose() * e_rho - e_rho).norm(), 0.0, kNullTolerance);
  // The fit still meets the targets (E/ρ moves by 1.01²).
  for (const TargetFit& t : r.targets) EXPECT_LT(std::abs(t.error()), kRecoveryTolerance);
}

TEST(ModelUpdating, PairsByMacWhenTheTargetsAreShuffled) {
  // Oracle: the true values again, the targets given out of order with their mode rows at three
  // DOFs; the pairing finds each target's mode (MAC 1 at the fit).
  const fem::Structure truth = fem::parse_structure(testing::kParameterFrame);
  const fem::FeModel fe = fem::assemble(truth);
  const ModalSolution modes = modal_analysis(fe, {.modes = 5});
  UpdateTargets targets{.pairing = TargetPairing::mac,
                        .dofs = {"tip:ux", "tip:uy", "knee:uy", "knee:rz"}};
  const ModalModel rows = modal_model(modes, fe.dofs, targets.dofs);
  for (const int k : {3, 0, 4, 1})
    targets.targets.push_back(
        {.frequency = modes.omega(k) / (2.0 * std::numbers::pi), .shape = rows.rows().col(k)});
  const std::vector<ParameterBounds> b =
      bounds(truth, {{"materials.alu.E", 1e10, 3e11}, {"joints.j2.stiffness", 10.0, 2000.0}});
  const UpdateResult r = update_structure(perturbed(truth, b, {1.1, 0.9}), b, targets);
  ASSERT_TRUE(r.converged) << r.stop_reason;
  const std::vector<int> expected = {4, 1, 5, 2};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.targets[i].mode, expected[i]);
    EXPECT_NEAR(*r.targets[i].mac, 1.0, kRecoveryTolerance);
  }
  EXPECT_NEAR(r.parameters[1].fitted, 150.0, kRecoveryTolerance * 150.0);
}

TEST(ModelUpdating, PairsByModeNumber) {
  // Oracle: the true values; the targets name their modes (1-based), out of order.
  const fem::Structure truth = fem::parse_structure(testing::kParameterFrame);
  const ModalSolution modes = modal_analysis(fem::assemble(truth), {.modes = 6});
  UpdateTargets targets{.pairing = TargetPairing::mode};
  for (const int mode : {5, 2, 6})
    targets.targets.push_back(
        {.frequency = modes.omega(mode - 1) / (2.0 * std::numbers::pi), .mode = mode});
  const std::vector<ParameterBounds> b = bounds(truth, {{"joints.j2.stiffness", 10.0, 2000.0}});
  const UpdateResult r = update_structure(perturbed(truth, b, {0.5}), b, targets);
  EXPECT_EQ(r.targets[0].mode, 5);
  EXPECT_EQ(r.targets[1].mode, 2);
  EXPECT_NEAR(r.parameters[0].fitted, 150.0, kRecoveryTolerance * 150.0);
}

TEST(ModelUpdating, PairsByKind) {
  // Oracle: the cantilever's first axial mode (√(E/ρ)/4L) and its first two bending modes; the
  // true E recovered from a 1.02²-stiffer beam's frequencies.
  fem::Structure beam = fem::parse_structure(testing::cantilever_yaml(12));
  const fem::FeModel fe = fem::assemble(beam);
  const ModalSolution modes = modal_analysis(fe, {.modes = 20});
  const std::vector<ModeClass> classes = classify_modes(fe, modes, Eigen::Vector3d::UnitY());
  UpdateTargets targets{.pairing = TargetPairing::kind};
  int axial = -1;
  for (int k = 0; k < 20 && axial < 0; ++k)
    if (classes[std::size_t(k)].kind == ModeKind::axial) axial = k;
  ASSERT_GE(axial, 2);
  const double scale = 1.02;
  targets.targets = {
      {.frequency = scale * modes.omega(axial) / (2 * std::numbers::pi), .kind = ModeKind::axial},
      {.frequency = scale * modes.omega(0) / (2 * std::numbers::pi), .kind = ModeKind::vertical},
      {.frequency = scale * modes.omega(1) / (2 * std::numbers::pi), .kind = ModeKind::vertical}};
  const std::vector<ParameterBounds> b = bounds(beam, {{"materials.steel.E", 1e11, 3e11}});
  const UpdateResult r = update_structure(beam, b, targets);
  EXPECT_EQ(r.targets[0].mode, axial + 1);
  EXPECT_EQ(r.targets[1].mode, 1);
  EXPECT_EQ(r.targets[2].mode, 2);
  EXPECT_NEAR(r.parameters[0].fitted, 2.0e11 * scale * scale, kRecoveryTolerance * 2.0e11);
}

TEST(ModelUpdating, ATargetBeyondTheBoundsStopsAtTheBound) {
  // Oracle: f ∝ √E, so targets 1.5× the cantilever's ask for E = 2.25·2e11 = 4.5e11; with the
  // upper bound 3e11 the (one-dimensional, convex in ln E near it) fit ends on that bound.
  const fem::Structure beam = fem::parse_structure(testing::cantilever_yaml(12));
  UpdateTargets targets = frequencies_of(beam, 3);
  for (FrequencyTarget& t : targets.targets) t.frequency *= 1.5;
  const UpdateResult r =
      update_structure(beam, bounds(beam, {{"materials.steel.E", 1e11, 3e11}}), targets);
  EXPECT_NEAR(r.parameters[0].fitted, 3e11, kRecoveryTolerance * 3e11);
  EXPECT_TRUE(r.parameters[0].at_bound);
  for (const TargetFit& t : r.targets)  // √(3/4.5) − 1 of every frequency
    EXPECT_NEAR(t.error(), std::sqrt(3e11 / 4.5e11) - 1.0, kRecoveryTolerance);
}

TEST(ModelUpdating, ConcurrentFitsEqualTheSerialOne) {
  // Oracle: the serial fit; the library keeps no shared mutable state (docs/architecture.md,
  // Threads), so two fits on two threads give the same result bit for bit.
  const fem::Structure truth = fem::parse_structure(testing::kParameterFrame);
  const std::vector<ParameterBounds> b =
      bounds(truth, {{"materials.alu.E", 1e10, 3e11}, {"joints.j2.stiffness", 10.0, 2000.0}});
  const UpdateTargets targets = frequencies_of(truth, 4);
  const fem::Structure start = perturbed(truth, b, {1.2, 0.8});
  const UpdateResult serial = update_structure(start, b, targets);
  UpdateResult results[2];
  std::thread first([&] { results[0] = update_structure(start, b, targets); });
  std::thread second([&] { results[1] = update_structure(start, b, targets); });
  first.join();
  second.join();
  for (const UpdateResult& r : results)
    for (std::size_t j = 0; j < b.size(); ++j)
      EXPECT_EQ(r.parameters[j].fitted, serial.parameters[j].fitted);
}

TEST(ModelUpdating, BadInputNamesWhatIsWrong) {
  const fem::Structure s = fem::parse_structure(testing::kParameterFrame);
  const UpdateTargets targets = frequencies_of(s, 3);
  auto message = [&](std::vector<ParameterBounds> b, const UpdateTargets& t,
                     UpdateOptions options = {}) {
    return thrown_message<InvalidArgument>([&] { update_structure(s, b, t, options); });
  };
  EXPECT_THAT(message(bounds(s, {{"materials.alu.E", 3e11, 1e10}}), targets),
              HasSubstr("parameter 'materials.alu.E': bounds [300000000000, 10000000000] are "
                        "empty or inverted"));
  EXPECT_THAT(message(bounds(s, {{"materials.alu.E", 1e11, 1e11}}), targets),
              HasSubstr("are empty or inverted"));
  EXPECT_THAT(message(bounds(s, {{"materials.alu.E", 1e11, 3e11}}), targets),
              HasSubstr("initial value 70000000000 outside its bounds"));
  EXPECT_THAT(message(bounds(s, {{"materials.alu.E", 0.0, 3e11}}), targets),
              HasSubstr("lower bound 0 is inadmissible (expected > 0)"));
  EXPECT_THAT(message(bounds(s, {{"materials.alu.E", 1e10, 3e11}, {"materials.alu.E", 1e10, 3e11}}),
                      targets),
              HasSubstr("given twice"));
  EXPECT_THAT(message({}, targets), HasSubstr("no parameters"));
  EXPECT_THAT(
      message(bounds(s, {{"materials.alu.E", 1e10, 3e11}}), frequencies_of(s, 3), {.modes = 2}),
      HasSubstr("3 targets, but only 2 flexible modes are computed"));
  UpdateTargets by_mode{.pairing = TargetPairing::mode};
  by_mode.targets = {{.frequency = 10.0, .mode = 40}};
  EXPECT_THAT(message(bounds(s, {{"materials.alu.E", 1e10, 3e11}}), by_mode, {.modes = 10}),
              HasSubstr("target 1 names mode 40, outside the flexible modes computed (1 … 10)"));
}

}  // namespace
}  // namespace quell
