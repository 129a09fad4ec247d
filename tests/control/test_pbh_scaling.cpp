// The PBH tests of stabilizability and detectability (Hautus 1969; Zhou, Doyle & Glover 1996,
// Thm. 3.2) under a diagonal scaling of the states, x = T x̃: (T⁻¹AT, T⁻¹B, CT) is the same system,
// so hinfsyn's and lqr's verdicts and γ must not change. Oracles: the unscaled plant's own
// verdict and γ (within the bisection's bracket); an uncontrollable mode built exactly (a
// similarity of a diagonal A whose B has no component on it), which every scaling must keep
// uncontrollable.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "control/first_order_problem.hpp"
#include "quell/base/error.hpp"
#include "quell/control/augw.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/lqr.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/control/noisy_plant.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/modal_models.hpp"
#include "quell_test/spec_lists.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
// HinfsynOptions::gamma_tol's default: both γ lie within 1e-3 (relative) above the optimum.
constexpr double kGammaBracket = 1e-3;
// The Riccati solutions of the two realizations differ by its residual tolerance (1e-8), which
// the 1e12 spread of the scales may amplify in K̃ T⁻¹.
constexpr double kSameGain = 1e-6;

// The states' scales spread by 1e12: x = T x̃, T = diag(10^-6 … 10^6).
StateSpace scaled_states(const StateSpace& P) { return testing::states_scaled(P, -6.0, 6.0); }

// The thesis's 2L2JM mixed-sensitivity plant (docs/hinf-designs.md, quell_test/thesis_designs.cpp):
// the 40-state modal model reduced by BMDC to 8 states, tip measured, both torques under
// makeweight's own realization of the roll-off Wu (B = [3000; 67082]), the tip weighted 250 /m,
// 10 N of disturbance and the sensor noise weight: 13 states.
StateSpace two_link_roll_off_problem() {
  const ModalModel modes = read_modal_table(testing::example("two_link/twolink_modes.csv"));
  const StateSpace plant =
      modal_state_space(
          modes, testing::inputs({"tau1=hinge_rot", "d=L6_disp:disturbance", "tau2=middle_rot"}),
          testing::outputs({"tip=tip_disp"}), ModalDamping::uniform(5e-5))
          .sys;
  ReductionOptions bmdc{.method = ReductionMethod::match_dc, .order = 8};
  bmdc.compute_hinf_error = false;
  const StateSpace P = noisy_plant(
      reduce(plant, bmdc).sys,
      {.disturbances = {1}, .controls = {0, 2}, .measured = {0}, .disturbance_scale = 10.0},
      makeweight_geometric_mean(1e-5, 400.0, 1.0));
  const StateSpace Wu = makeweight_geometric_mean(0.05, 300.0, 500.0, 2);
  return augw(P, weight_gain(250.0), diagonal_weight({Wu, Wu}), std::nullopt);
}

TEST(PbhScaling, HinfsynGivesTheSameGammaWithTheStatesScaledBy1e12) {
  const StateSpace P = two_link_roll_off_problem();
  const HinfResult nominal = hinfsyn(P, 1, 2);
  const HinfResult scaled = hinfsyn(scaled_states(P), 1, 2);
  EXPECT_NEAR(scaled.gamma, nominal.gamma, kGammaBracket * nominal.gamma);
  ASSERT_TRUE(nominal.closed_loop_hinf && scaled.closed_loop_hinf);
  EXPECT_LE(*scaled.closed_loop_hinf, scaled.gamma * (1.0 + testing::kNormSlack));
}

// A = V diag(1, −1, −2, −3) V⁻¹ with V seeded and dense, B = V b: the mode at +1 is
// uncontrollable iff b₀ = 0 (wᴴ = e₀ᵀV⁻¹ is its left eigenvector, wᴴB = b₀), whatever T.
struct HiddenMode {
  Matrix A, B;
};

HiddenMode hidden_mode(double b0) {
  std::mt19937 generator(2026);
  std::uniform_real_distribution<double> entry(-0.5, 0.5);
  Matrix V = Matrix::Identity(4, 4);
  for (Eigen::Index i = 0; i < 4; ++i)
    for (Eigen::Index j = 0; j < 4; ++j) V(i, j) += entry(generator);
  const Vector lambda = (Vector(4) << 1.0, -1.0, -2.0, -3.0).finished();
  const Vector b = (Vector(4) << b0, 1.0, 1.0, 1.0).finished();
  return {V * lambda.asDiagonal() * V.inverse(), V * b};
}

// The same LQR problem in x = T x̃ has Q̃ = T Q T and the gain K̃ = K T.
TEST(PbhScaling, AnUncontrollableModeStaysUncontrollableUnderEveryScaling) {
  const Vector t =
      Vector::LinSpaced(4, -6.0, 6.0).unaryExpr([](double e) { return std::pow(10.0, e); });
  for (const double b0 : {0.0, 1e-3}) {
    const HiddenMode h = hidden_mode(b0);
    const StateSpace sys(h.A, h.B, Matrix::Identity(4, 4));
    const StateSpace scaled = scaled_states(sys);
    const Matrix Q = Matrix::Identity(4, 4), Qs = Matrix(t.asDiagonal()) * Matrix(t.asDiagonal());
    const Matrix R = Matrix::Identity(1, 1);
    if (b0 == 0.0) {
      for (const auto& [s, q] : {std::pair{sys, Q}, std::pair{scaled, Qs}})
        EXPECT_THAT(
            [&] { (void)lqr(s, q, R); },
            ::testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                "the mode at lambda = 1+0i (1 rad/s) is not stabilizable from the inputs")));
      continue;
    }
    const Matrix K = lqr(sys, Q, R).K, Ks = lqr(scaled, Qs, R).K;
    EXPECT_LE((Ks * t.cwiseInverse().asDiagonal() - K).norm(), kSameGain * K.norm());
  }
}

}  // namespace
}  // namespace quell
