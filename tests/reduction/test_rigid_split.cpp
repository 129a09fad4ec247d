// Rigid/oscillatory split: G_rigid + G_osc = G (frequency response by a direct solve) and the
// selection rules on the thesis models.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <complex>
#include <random>

#include "quell/base/error.hpp"
#include "quell/reduction/balreal.hpp"
#include "quell/reduction/rigid_split.hpp"
#include "quell_test/modal_models.hpp"
#include "quell_test/thesis_models.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

ComplexMatrix response(const StateSpace& sys, double omega) {
  const ComplexMatrix sI =
      Complex(0.0, omega) * ComplexMatrix::Identity(sys.nx(), sys.nx()) - sys.A().cast<Complex>();
  return sys.C().cast<Complex>() * sI.partialPivLu().solve(sys.B().cast<Complex>()) +
         sys.D().cast<Complex>();
}

// Oracle: G(jω) = C (jωI − A)⁻¹ B + D computed on the full model, against the sum of the parts
// and against the re-attached model.
TEST(RigidSplit, PartsAddUpTwoLink) {
  const StateSpace sys = testing::two_link();
  const RigidSplit split = rigid_split(sys, {});
  EXPECT_EQ(split.rigid_modes, (std::vector<Index>{1, 2}));
  EXPECT_EQ(split.rigid.nx(), 4);
  EXPECT_EQ(split.oscillatory.nx(), 36);
  const StateSpace joined = reattach(split, split.oscillatory);
  for (const double omega : {0.5, 170.0, 3000.0}) {
    const ComplexMatrix G = response(sys, omega);
    const ComplexMatrix parts = response(split.rigid, omega) + response(split.oscillatory, omega);
    EXPECT_LE((parts - G).norm(), 1e-12 * G.norm()) << omega;
    EXPECT_LE((response(joined, omega) - G).norm(), 1e-12 * G.norm()) << omega;
  }
  // Rigid states first, as Appendix L prints the BMDC model.
  EXPECT_EQ(joined.A().topLeftCorner(4, 4), sys.A().topLeftCorner(4, 4));
}

// Oracle: the printed ω of Appendix M (modes 1, 2: ω² = 0, 0.63; mode 4: ω² = 3521.79).
TEST(RigidSplit, FiveDofAutomaticAndThesisList) {
  const StateSpace sys = testing::five_dof();
  const RigidSplit automatic = rigid_split(sys, {});
  EXPECT_EQ(automatic.rigid_modes, (std::vector<Index>{1, 2}));
  const RigidSplit thesis = rigid_split(sys, RigidSelection::parse("1,2,4"));
  EXPECT_EQ(thesis.rigid_modes, (std::vector<Index>{1, 2, 4}));
  EXPECT_EQ(thesis.rigid_states, (std::vector<Index>{0, 1, 2, 3, 6, 7}));
  bool warned_mode4 = false;
  for (const auto& warning : thesis.warnings)
    warned_mode4 = warned_mode4 || warning.rfind("mode 4 ", 0) == 0;
  EXPECT_TRUE(warned_mode4);
  const RigidSplit counted = rigid_split(sys, RigidSelection::parse("3"));
  EXPECT_EQ(counted.rigid_modes, (std::vector<Index>{1, 2, 3}));  // ω = 0, 0.79, 52.2 rad/s
}

// Oracle: the modes' decay ζω, counted independently. 100 modes with ω log-uniform in 5 … 5000
// rad/s and ζ = 5e-5 under an explicit count of 0: those with ζω ≤ 1e-3 (ω ≤ 20 rad/s) are
// against the automatic rule, those within a factor 3 above it near it; each kind is one line
// naming its count (not one line per mode), and a single mode keeps its own line.
TEST(RigidSplit, ManyModesAgainstTheRuleAreOneWarning) {
  const StateSpace sys = testing::random_modal_model(100, 5e-5, 5.0, 5000.0, 1, 1, 3);
  std::vector<Index> against, near;
  for (Index k = 0; k < 100; ++k) {
    const double decay = -sys.A()(2 * k + 1, 2 * k + 1) / 2;  // ζω, from −2ζω on the diagonal
    if (decay <= 1e-3) against.push_back(k + 1);
    if (decay > 1e-3 && decay <= 3e-3) near.push_back(k + 1);
  }
  ASSERT_GT(against.size(), 3u);
  ASSERT_GT(near.size(), 3u);
  const RigidSplit split = rigid_split(sys, RigidSelection::parse("0"));
  ASSERT_EQ(split.warnings.size(), 2u);
  const auto expect_summary = [](const std::string& warning, const std::vector<Index>& modes,
                                 const char* verdict) {
    EXPECT_EQ(warning.rfind(fmt::format("{} modes between mode {} and mode {} ", modes.size(),
                                        modes.front(), modes.back()),
                            0),
              0u)
        << warning;
    EXPECT_NE(warning.find(verdict), std::string::npos) << warning;
  };
  expect_summary(split.warnings[0], against, "each is taken as oscillatory, but");
  expect_summary(split.warnings[1], near, "each is within a factor 3");
  const RigidSplit one =
      rigid_split(testing::single_mode(5.0, 5e-5, 1.0, 1.0), RigidSelection::parse("0"));
  ASSERT_EQ(one.warnings.size(), 1u);
  EXPECT_EQ(one.warnings[0].rfind("mode 1 (|lambda| = 5 rad/s", 0), 0u) << one.warnings[0];
}

// Oracle: G(jω) by a direct solve, and the HSVs of the oscillatory part, which do not depend on
// the coordinates: the 2L2JM in seeded random coordinates (A no longer modal) goes through the
// Schur decoupling (TB01KD) and must give the modal split's parts.
TEST(RigidSplit, GeneralAThroughSchurDecoupling) {
  // The random coordinates mix the rigid states with ones scaled by ω² up to 1.6e8: the direct
  // solve and the decoupling both lose about 1e8·eps (measured 1e-7 relative).
  constexpr double kGeneralCoordinates = 1e-6;
  const StateSpace modal = testing::two_link();
  std::mt19937 generator(17);
  std::normal_distribution<double> normal;
  Matrix T = Matrix::Identity(40, 40);
  for (auto& x : T.reshaped()) x += 0.1 * normal(generator);
  const Matrix Tinv = T.inverse();
  const StateSpace sys(Tinv * modal.A() * T, Tinv * modal.B(), modal.C() * T, modal.D());
  const RigidSplit split = rigid_split(sys, {});
  EXPECT_EQ(split.rigid.nx(), 4);
  EXPECT_EQ(split.oscillatory.nx(), 36);
  EXPECT_TRUE(split.rigid_modes.empty());
  for (const double omega : {0.5, 170.0, 3000.0}) {
    const ComplexMatrix G = response(sys, omega);
    const ComplexMatrix parts = response(split.rigid, omega) + response(split.oscillatory, omega);
    EXPECT_LE((parts - G).norm(), kGeneralCoordinates * G.norm()) << omega;
  }
  const Vector expected = hsvd(rigid_split(modal, {}).oscillatory);
  const Vector hsv = hsvd(split.oscillatory);
  for (Eigen::Index k = 0; k < 8; ++k) EXPECT_NEAR(hsv(k) / expected(k), 1.0, 1e-6) << k;
}

// Oracle: zero rigid modes need no modal structure: the oscillatory part is the model itself
// (the same matrices, so the same HSVs, computed on the input model directly).
TEST(RigidSplit, ZeroRigidModesOnAGeneralA) {
  const StateSpace modal = testing::cantilever();
  Matrix A = modal.A();
  A(0, 5) = 1.0;  // not modal (and still stable: a small coupling of two damped modes)
  const StateSpace sys(A, modal.B(), modal.C(), modal.D());
  const RigidSplit split = rigid_split(sys, RigidSelection::parse("0"));
  EXPECT_EQ(split.rigid.nx(), 0);
  EXPECT_TRUE(split.rigid_modes.empty());
  EXPECT_EQ(split.oscillatory.A(), sys.A());
  EXPECT_EQ(split.oscillatory.B(), sys.B());
  EXPECT_EQ(split.oscillatory.C(), sys.C());
  EXPECT_EQ(split.oscillatory_states.size(), static_cast<std::size_t>(sys.nx()));
  EXPECT_EQ(hsvd(split.oscillatory), hsvd(sys));
}

TEST(RigidSplit, BadInput) {
  EXPECT_THROW(RigidSelection::parse("two"), InvalidArgument);
  EXPECT_THROW(RigidSelection::parse("1,,2"), InvalidArgument);
  const StateSpace sys = testing::cantilever();
  EXPECT_TRUE(rigid_split(sys, {}).rigid_modes.empty());
  EXPECT_THROW(rigid_split(sys, RigidSelection::parse("21")), InvalidArgument);
  EXPECT_THROW(rigid_split(sys, RigidSelection::parse("1,21")), InvalidArgument);
  EXPECT_THROW(rigid_split(sys, RigidSelection::parse("2,2")), InvalidArgument);
  Matrix A = sys.A();
  A(0, 5) = 1.0;  // not modal: counts and lists need modes
  EXPECT_THROW(rigid_split(StateSpace(A, sys.B(), sys.C()), RigidSelection::parse("1")),
               InvalidArgument);
}

}  // namespace
}  // namespace quell
