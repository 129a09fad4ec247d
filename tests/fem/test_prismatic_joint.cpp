// The prismatic (telescopic) joint (docs/structure-format.md `joints`, type prismatic) against
// closed forms: at full overlap the clamped telescope is one beam of the summed stiffness; at an
// extension it is the stepped cantilever of the unit-load method; the axial drive mode is the
// mass on a spring (with the inner's own axial flexibility, the rod-on-a-spring frequency
// equation); the bearing stations follow the extension; and every bad geometry's message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <numbers>
#include <string>

#include "../thrown_message.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"

namespace quell::fem {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// Bearing springs of 1e12 N/m and N·m/rad against the beams' own 3EI/L³ ≈ 9e3 N/m and
// EI/L ≈ 3e3 N·m: the penalty's compliance is ~1e-8 of the beam's (measured ≤ 3.3e-8).
constexpr double kPenalty = 1e-7;
// Frequencies of the same discrete model assembled two ways, within the penalty's share
// (measured 7.9e-9).
constexpr double kSameModel = 1e-7;

// Steel outer (20 × 20 mm), aluminium inner (15 × 15 mm), both 1 m, clamped at the outer's root;
// the inner in the frame of the extension q (0: full overlap).
constexpr double kEo = 2.0e11, kIo = 0.02 * 0.02 * 0.02 * 0.02 / 12.0;
constexpr double kEi = 7.1e10, kIi = 0.015 * 0.015 * 0.015 * 0.015 / 12.0;

std::string telescope_yaml(int elements, const std::string& drive = "1e12", int mechanisms = 0) {
  return fmt::format(R"(dimension: 2d
mechanisms: {2}
materials:
  steel: {{E: 2.0e11, rho: 7850}}
  aluminium: {{E: 7.1e10, rho: 2770}}
sections:
  outer: {{shape: rectangle, width: 0.02, height: 0.02}}
  inner: {{shape: rectangle, width: 0.015, height: 0.015}}
joint_variables:
  q: {{type: prismatic, axis: [1, 0], range: [0, 1.2]}}
nodes:
  root: [0, 0]
  tip: [1, 0]
  inner_root: {{frame: q, at: [0, 0]}}
  inner_tip: {{frame: q, at: [1, 0]}}
links:
  outer: {{from: root, to: tip, material: steel, section: outer, elements: {0}}}
  inner: {{from: inner_root, to: inner_tip, material: aluminium, section: inner, elements: {0}}}
joints:
  telescope: {{type: prismatic, outer: outer, inner: inner, translation: 1e12, rotation: 1e12,
              drive: {1}}}
supports:
  root: fixed
)",
                     elements, drive, mechanisms);
}

// The static deflection at `address` under a unit force there (K u = f, sparse Cholesky).
double compliance(const FeModel& fe, const std::string& address) {
  const Eigen::VectorXd f = Eigen::VectorXd(fe.dofs.functional(address));
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> K(fe.K);
  EXPECT_EQ(K.info(), Eigen::Success);
  return f.dot(K.solve(f));
}

// The frequencies [rad/s], ascending, of a structure without mechanisms, from the eigenvalues
// μ = 1/ω² of M φ = μ K φ (dense): their error is ε relative to the largest μ, so the penalty
// springs' ω² ~ 1e14 do not spoil the lowest modes as they would in K φ = ω² M φ.
Eigen::VectorXd frequencies_rad_s(const FeModel& fe) {
  const Eigen::MatrixXd K(fe.K), M(fe.M);
  const Eigen::VectorXd mu =
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(M, K, Eigen::EigenvaluesOnly)
          .eigenvalues()
          .reverse();
  return mu.cwiseInverse().cwiseSqrt();
}

// Oracle: at full overlap both members are clamped at the root and tied at the tip in deflection
// and slope; each is loaded at its ends only, so each bends as the same cubic and the telescope
// is one cantilever of stiffness EoIo + EiIi: tip compliance L³/(3ΣEI) for any mesh.
TEST(PrismaticJoint, FullOverlapIsOneBeamOfTheSummedStiffness) {
  for (const int elements : {1, 4, 12}) {
    const FeModel fe = assemble(parse_structure(telescope_yaml(elements)));
    const double expected = 1.0 / (3.0 * (kEo * kIo + kEi * kIi));
    EXPECT_NEAR(compliance(fe, "inner_tip:uy") / expected, 1.0, kPenalty) << elements;
    EXPECT_NEAR(compliance(fe, "tip:uy") / expected, 1.0, kPenalty) << elements;
  }
}

// Oracle: with one element per member the tied pair has the end DOFs of one element, so its K and
// M are one element's with the summed EI and ρA: the same frequencies as that beam.
TEST(PrismaticJoint, FullOverlapModesOfOneElementAreTheSummedBeams) {
  const FeModel telescope = assemble(parse_structure(telescope_yaml(1)));
  const double A_o = 0.02 * 0.02, A_i = 0.015 * 0.015;
  const FeModel summed =
      assemble(parse_structure(fmt::format(R"(dimension: 2d
materials:
  unit: {{E: 1.0, rho: 1.0}}
sections:
  summed: {{A: {}, I: {}}}
nodes:
  root: [0, 0]
  tip: [1, 0]
links:
  beam: {{from: root, to: tip, material: unit, section: summed, elements: 1}}
supports:
  root: fixed
)",
                                           7850 * A_o + 2770 * A_i, kEo * kIo + kEi * kIi)));
  const Eigen::VectorXd f = frequencies_rad_s(telescope), g = frequencies_rad_s(summed);
  // The summed beam's axial mode has EA = ρA (E = 1 there): compare the two bending modes.
  const Eigen::VectorXd bending_f = f.head(2), bending_g = g.tail(2);
  for (Eigen::Index k = 0; k < 2; ++k)
    EXPECT_NEAR(bending_f(k) / bending_g(k), 1.0, kSameModel) << k;
}

// Oracle: at extension a the telescope is a stepped cantilever — EoIo over [0, a], EoIo + EiIi
// over the overlap [a, 1], EiIi over [1, 1 + a] — whose tip compliance under a unit tip load is
// ∫ (L − x)² / EI(x) dx (the unit-load method), L = 1 + a.
TEST(PrismaticJoint, ExtendedTelescopeIsTheSteppedCantilever) {
  const Structure s = parse_structure(telescope_yaml(10));
  for (const double a : {0.25, 0.3, 0.731}) {
    const FeModel fe = assemble(structure_at_pose(s, parse_pose(s, fmt::format("q={}", a))));
    const double L = 1.0 + a;
    auto cube = [](double x) { return x * x * x / 3.0; };
    const double expected = (cube(L) - cube(L - a)) / (kEo * kIo) +
                            (cube(L - a) - cube(L - 1.0)) / (kEo * kIo + kEi * kIi) +
                            cube(L - 1.0) / (kEi * kIi);
    EXPECT_NEAR(compliance(fe, "inner_tip:uy") / expected, 1.0, kPenalty) << a;
  }
}

// Oracle: the bearing stations follow the extension — the outer has a mesh node where the inner's
// root is, the inner one where the outer's tip is, and no element shorter than the split allows.
TEST(PrismaticJoint, StationsFollowTheExtension) {
  const Structure s = parse_structure(telescope_yaml(10));
  const FeModel fe = assemble(structure_at_pose(s, parse_pose(s, "q=0.731")));
  EXPECT_NO_THROW((void)fe.dofs.functional("outer@0.731:uy"));
  EXPECT_NO_THROW((void)fe.dofs.functional("inner@0.269:uy"));
  double shortest = 1.0;
  for (const FeElement& e : fe.elements) shortest = std::min(shortest, e.length);
  EXPECT_GT(shortest, 0.269 / 3 - 1e-12);  // 0.269 m of the inner outside: 3 of its 10 elements
}

// The lowest root of βL·tan(βL) = kL/EA (a rod, free at one end, on an axial spring k at the
// other: u = cos β(L − x), EA·u'(0) = k·u(0)), by Newton's method from the rigid-rod value.
double rod_on_spring_root(double k, double EA, double L) {
  const double c = k * L / EA;
  double x = std::sqrt(c);
  for (int i = 0; i < 50; ++i)
    x -= (x * std::tan(x) - c) / (std::tan(x) + x / std::pow(std::cos(x), 2));
  return x / L;
}

// Oracle: the inner on the drive spring k at full overlap (its rear bearing at the clamped root):
// ω = √(k/m) for a rigid inner (m = ρAL), exactly βc with βL tan βL = kL/EA for the flexible one.
TEST(PrismaticJoint, AxialDriveModeIsTheMassOnItsSpring) {
  const double k = 2.0e4, A = 0.015 * 0.015, m = 2770 * A * 1.0, EA = kEi * A;
  const FeModel fe = assemble(parse_structure(telescope_yaml(10, fmt::format("{}", k))));
  const Eigen::VectorXd w = frequencies_rad_s(fe);
  const double exact = rod_on_spring_root(k, EA, 1.0) * std::sqrt(kEi / 2770);
  Eigen::Index axial = 0;
  (w.array() - exact).abs().minCoeff(&axial);
  EXPECT_NEAR(w(axial) / exact, 1.0, 2e-6);  // 10 axial elements: 5.2e-7 (measured)
  // kL/EA = 1.25e-3: the rigid inner is off by kL/6EA = 2.08e-4 (measured 2.08e-4)
  EXPECT_NEAR(w(axial) / std::sqrt(k / m), 1.0, 1e-3);
}

// Oracle: without a drive the axial slide is a mechanism, which assemble counts.
TEST(PrismaticJoint, FreeAxialMotionIsAMechanism) {
  EXPECT_THAT(testing::thrown_message<FileError>(
                  [] { (void)assemble(parse_structure(telescope_yaml(4, "0"))); }),
              AllOf(HasSubstr("mechanisms"), HasSubstr("1 rigid-body mode(s) but declares 0")));
  const FeModel fe = assemble(parse_structure(telescope_yaml(4, "0", 1)));
  ASSERT_EQ(fe.rigid_modes.cols(), 1);
  const Eigen::VectorXd slide = fe.rigid_modes.col(0) / fe.rigid_modes.col(0).norm();
  EXPECT_GT(std::abs(Eigen::VectorXd(fe.dofs.functional("inner_tip:ux")).dot(slide)), 0.1);
  EXPECT_NEAR(Eigen::VectorXd(fe.dofs.functional("tip:ux")).dot(slide), 0.0, 1e-12);
  EXPECT_NEAR(Eigen::VectorXd(fe.dofs.functional("inner_tip:uy")).dot(slide), 0.0, 1e-12);
}

// Bad input: an extension that makes the overlap vanish (inside the joint's range), one outside
// the range, and geometry the joint cannot be: one clear message each.
TEST(PrismaticJoint, BadExtensionsAndGeometry) {
  const Structure s = parse_structure(telescope_yaml(4));
  auto pose_error = [&](const std::string& pose) {
    return testing::thrown_message<InvalidArgument>(
        [&] { (void)structure_at_pose(s, parse_pose(s, pose)); });
  };
  EXPECT_THAT(pose_error("q=1.1"),
              AllOf(HasSubstr("joint 'telescope'"),
                    HasSubstr("overlap of 'inner' and 'outer' "
                              "vanishes"),
                    HasSubstr("0.1 m beyond the outer's tip"), HasSubstr("at pose q=1.1 m")));
  EXPECT_THAT(pose_error("q=1"), HasSubstr("vanishes"));
  EXPECT_THAT(pose_error("q=1.5"), AllOf(HasSubstr("q = 1.5 m"), HasSubstr("outside its range")));
  auto read_error = [](const std::string& from, const std::string& to) {
    std::string text = telescope_yaml(4);
    text.replace(text.find(from), from.size(), to);
    return testing::thrown_message<FileError>([&] { (void)parse_structure(text, "t.yaml"); });
  };
  EXPECT_THAT(
      read_error("inner_root: {frame: q, at: [0, 0]}", "inner_root: {frame: q, at: [0, 0.1]}"),
      AllOf(HasSubstr("t.yaml:"), HasSubstr("joints.telescope"), HasSubstr("not parallel")));
  EXPECT_THAT(
      read_error("inner_tip: {frame: q, at: [1, 0]}", "inner_tip: {frame: q, at: [0.5, 0]}"),
      HasSubstr("the inner link's tip is inside the outer link"));
  EXPECT_THAT(
      read_error("inner_root: {frame: q, at: [0, 0]}", "inner_root: {frame: q, at: [-0.2, 0]}"),
      HasSubstr("0.2 m behind the outer link's root"));
  EXPECT_THAT(read_error("translation: 1e12, ", ""),
              AllOf(HasSubstr("joints.telescope"), HasSubstr("translation")));
  EXPECT_THAT(read_error("inner: inner, translation", "inner: outer, translation"),
              HasSubstr("must differ from the outer link"));
}

}  // namespace
}  // namespace quell::fem
