// Gramians against closed forms and the Lyapunov residual.
#include <gtest/gtest.h>

#include <Eigen/SparseCore>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "analysis/modal_lyapunov.hpp"
#include "matrix_compare.hpp"
#include "quell/analysis/gram.hpp"
#include "quell/base/error.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace {

// Relative accuracy of the Bartels–Stewart solution on one decoupled 2×2 block.
constexpr double kGramTol = 1e-10;
// Modal vs dense Gramians, entry (i, j) relative to √(Wᵢᵢ Wⱼⱼ) (the Cauchy–Schwarz bound of a
// positive semidefinite matrix, so slow and fast modes count alike): the 1e-10.
constexpr double kPathAgreement = 1e-10;

// max |X(i,j) − Y(i,j)| / √(Y(i,i) Y(j,j)).
double scaled_difference(const Matrix& X, const Matrix& Y) {
  const Vector d = Y.diagonal().cwiseSqrt();
  return ((X - Y).array() / (d * d.transpose()).array()).abs().maxCoeff();
}

// Oracle: closed form Wc = diag(b²/(4ζω³), b²/(4ζω)) for x1' = x2, x2' = −ω²x1 − 2ζωx2 + b u,
// through the modal path (automatic) and the dense path up to ω = 5e4 (the range lyap states).
TEST(Gram, SingleModeControllabilityClosedForm) {
  for (const GramMethod method : {GramMethod::automatic, GramMethod::dense})
    for (const double omega : {1.0, 100.0, 5e4, 1e6})
      for (const double zeta : {5e-5, 0.02}) {
        if (method == GramMethod::dense && omega > 5e4) continue;
        const double b = 3.0;
        const Matrix Wc =
            gram(testing::single_mode(omega, zeta, b, 1.0), GramianType::controllability, method);
        Matrix expected = Matrix::Zero(2, 2);
        expected.diagonal() << b * b / (4 * zeta * omega * omega * omega),
            b * b / (4 * zeta * omega);
        EXPECT_NEAR(Wc(0, 0) / expected(0, 0), 1.0, kGramTol) << omega << " " << zeta;
        EXPECT_NEAR(Wc(1, 1) / expected(1, 1), 1.0, kGramTol) << omega << " " << zeta;
        EXPECT_LE(std::abs(Wc(0, 1)), kGramTol * std::sqrt(expected(0, 0) * expected(1, 1)));
      }
}

// Oracle: the residual Aᵀ Wo + Wo A + Cᵀ C, independent of the solver.
TEST(Gram, ObservabilityResidual) {
  const StateSpace sys = testing::random_modal_model(10, 0.01, 1.0, 1e3, 2, 3, 11);
  const Matrix Wo = gram(sys, GramianType::observability);
  const Matrix& A = sys.A();
  const Matrix residual = A.transpose() * Wo + Wo * A + sys.C().transpose() * sys.C();
  EXPECT_LE(residual.norm(), 1e-10 * (2 * A.norm() * Wo.norm() + sys.C().squaredNorm()));
}

// Oracle: closed form Wc = b²/(1 − a²) of x[k+1] = a x[k] + b u[k].
TEST(Gram, DiscreteScalarClosedForm) {
  const StateSpace sys(Matrix::Constant(1, 1, -0.9), Matrix::Constant(1, 1, 2.0),
                       Matrix::Ones(1, 1), Matrix::Zero(1, 1), 0.1);
  EXPECT_NEAR(gram(sys, GramianType::controllability)(0, 0), 4.0 / 0.19, 1e-12 * 4.0 / 0.19);
}

// Oracle: the dense path (SB03MD); 200 and 800 states, ζ = 5e-5, ω log-uniform in [1, 1e6].
TEST(Gram, ModalPathAgreesWithDense) {
  for (const Eigen::Index modes : {100, 400}) {
    const StateSpace sys = testing::random_modal_model(modes, 5e-5, 1.0, 1e6, 2, 3, 7);
    for (const GramianType type : {GramianType::controllability, GramianType::observability}) {
      const Matrix modal = gram(sys, type, GramMethod::modal);
      const Matrix dense = gram(sys, type, GramMethod::dense);
      const double difference = scaled_difference(modal, dense);
      EXPECT_LE(difference, kPathAgreement) << 2 * modes << " states";
      std::printf("%ld states: scaled difference %.3g\n", 2 * modes, difference);
    }
  }
}

// Oracle: the backward error ‖R̃‖_F / (2‖Ã‖_F‖W̃‖_F + ‖Q̃‖_F) of R = A Wc + Wc Aᵀ + B Bᵀ in the
// coordinates x̃ = D⁻¹x, D = blkdiag(1, ωᵢ) where the equation is well scaled (unscaled, ω² ≈ 1e12
// multiplies the rounding of Wc), at ω up to 1e6 where the dense path is not checked.
TEST(Gram, ModalBackwardErrorUpToOneMegaRadian) {
  const StateSpace sys = testing::random_modal_model(30, 5e-5, 1e3, 1e6, 1, 1, 3);
  const Matrix Wc = gram(sys, GramianType::controllability, GramMethod::modal);
  Vector d = Vector::Ones(sys.nx());
  for (Eigen::Index k = 0; k < sys.nx(); k += 2) d(k + 1) = std::sqrt(-sys.A()(k + 1, k));
  const Matrix A = d.cwiseInverse().asDiagonal() * sys.A() * d.asDiagonal();
  const Matrix W = d.cwiseInverse().asDiagonal() * Wc * d.cwiseInverse().asDiagonal();
  const Matrix B = d.cwiseInverse().asDiagonal() * sys.B();
  const Matrix Q = B * B.transpose();
  const Matrix residual = A * W + W * A.transpose() + Q;
  EXPECT_LE(residual.norm() / (2 * A.norm() * W.norm() + Q.norm()), 1e-14);
}

// Oracle: the dense Stein solver (SB03MD, discrete) on a block-diagonal discrete model.
TEST(Gram, ModalDiscreteAgreesWithDense) {
  Matrix A = Matrix::Zero(5, 5);
  A.block<2, 2>(0, 0) << 0.9, 0.3, -0.3, 0.9;
  A.block<2, 2>(2, 2) << 0.5, 0.1, 0.0, -0.2;
  A(4, 4) = 0.7;
  Matrix B(5, 2);
  B << 1, 0, 0, 1, 2, 1, -1, 0.5, 0.3, 0.2;
  const StateSpace sys(A, B, Matrix::Ones(1, 5), Matrix::Zero(1, 2), 0.01);
  ASSERT_TRUE(modal_blocks(A).has_value());
  EXPECT_TRUE(testing::matrices_near(gram(sys, GramianType::controllability, GramMethod::modal),
                                     gram(sys, GramianType::controllability, GramMethod::dense),
                                     kGramTol));
}

// A block-diagonal A from its diagonal blocks, and B, C standard normal (seeded).
StateSpace block_diagonal_model(const std::vector<Matrix>& blocks, double Ts, unsigned seed) {
  Eigen::Index n = 0;
  for (const Matrix& block : blocks) n += block.rows();
  Matrix A = Matrix::Zero(n, n);
  Eigen::Index start = 0;
  for (const Matrix& block : blocks) {
    A.block(start, start, block.rows(), block.rows()) = block;
    start += block.rows();
  }
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  Matrix B(n, 2), C(3, n);
  for (auto& x : B.reshaped()) x = normal(generator);
  for (auto& x : C.reshaped()) x = normal(generator);
  return StateSpace(A, B, C, Matrix::Zero(3, 2), Ts);
}

Matrix mode_block(double omega, double zeta) {
  Matrix block(2, 2);
  block << 0.0, 1.0, -omega * omega, -2.0 * zeta * omega;
  return block;
}

// exp(A T) of a 2×2 block with eigenvalues σ ± jν: e^{σT}(cos(νT) I + sin(νT)/ν (A − σI)).
Matrix discrete_mode_block(double omega, double zeta, double Ts) {
  const Matrix A = mode_block(omega, zeta);
  const double sigma = -zeta * omega, nu = omega * std::sqrt(1.0 - zeta * zeta);
  const Matrix shifted = A - sigma * Matrix::Identity(2, 2);
  return std::exp(sigma * Ts) *
         (std::cos(nu * Ts) * Matrix::Identity(2, 2) + std::sin(nu * Ts) / nu * shifted);
}

void expect_modal_agrees_with_dense(const StateSpace& sys) {
  ASSERT_TRUE(modal_blocks(sys.A()).has_value());
  for (const GramianType type : {GramianType::controllability, GramianType::observability}) {
    const double difference =
        scaled_difference(gram(sys, type, GramMethod::modal), gram(sys, type, GramMethod::dense));
    EXPECT_LE(difference, kPathAgreement) << (type == GramianType::controllability ? "Wc" : "Wo");
  }
}

// Oracle: the dense path (SB03MD). The modal path mixes its closed form (lightly and well damped
// modes, a non-modal complex block) with its Kronecker fallback (an overdamped block with real
// eigenvalues, nearly critically damped blocks whose eigenvectors are nearly parallel: at
// ζ = 1 − 1e-8, κ(V) ≈ 1.4e4 and the closed form would lose κ(V)²ε ≈ 4e-8; 1×1 blocks) in one
// model, pairs of all kinds.
TEST(Gram, ModalMixedBlocksAgreeWithDense) {
  Matrix complex_block(2, 2);
  complex_block << -1.0, 4.0, -2.0, -3.0;
  const std::vector<Matrix> blocks{
      mode_block(30.0, 5e-5), mode_block(50.0, 1.5),        Matrix::Constant(1, 1, -7.0),
      mode_block(200.0, 0.3), mode_block(80.0, 0.999),      mode_block(120.0, 1.0 - 1e-8),
      complex_block,          Matrix::Constant(1, 1, -0.5), mode_block(1e3, 5e-5)};
  expect_modal_agrees_with_dense(block_diagonal_model(blocks, 0.0, 5));
}

// Oracle: the dense Stein solver (SB03MD, discrete) on lightly damped discretized modes
// (|λ| = e^{−ζωT}, 1 − |λ| down to 5e-6: the Stein denominators λᵢλ̄ⱼ − 1 are small; the dense
// solver's own error grows like ε/(1 − |λ|²), 2e-10 at 1 − |λ| = 5e-7) mixed with a
// real-eigenvalue block and a 1×1 block (the Kronecker fallback).
TEST(Gram, ModalDiscreteLightlyDampedAgreesWithDense) {
  Matrix real_block(2, 2);
  real_block << 0.5, 0.1, 0.0, -0.2;
  const double Ts = 1e-3;
  const std::vector<Matrix> blocks{discrete_mode_block(100.0, 5e-5, Ts),
                                   discrete_mode_block(300.0, 5e-5, Ts),
                                   discrete_mode_block(300.0 * (1.0 + 1e-6), 5e-5, Ts),
                                   real_block,
                                   discrete_mode_block(2e3, 0.05, Ts),
                                   Matrix::Constant(1, 1, 0.7)};
  expect_modal_agrees_with_dense(block_diagonal_model(blocks, Ts, 9));
}

// Oracle: the dense path (SB03MD). Two modes of nearly (ω and ω(1 + 1e-9)) or exactly the same
// frequency: λᵢ + λ̄ⱼ ≈ −2ζω, so the cross block is as large as the diagonal ones and its
// denominator rests on the damping alone.
TEST(Gram, ModalNearCoincidentFrequenciesAgreeWithDense) {
  for (const double offset : {1e-9, 0.0})
    for (const double omega : {1.0, 300.0, 4e4}) {
      const std::vector<Matrix> blocks{mode_block(omega, 5e-5),
                                       mode_block(omega * (1.0 + offset), 5e-5)};
      SCOPED_TRACE(::testing::Message() << "omega " << omega << " offset " << offset);
      expect_modal_agrees_with_dense(block_diagonal_model(blocks, 0.0, 17));
    }
}

// Oracle: the residual ‖A Wc + Wc Aᵀ + B Bᵀ‖_F / ‖B Bᵀ‖_F, independent of the solver, on a
// thesis-like 800-state model (ζ = 5e-5, ω log-uniform in [50, 5e4], inputs on the velocities).
// Mode by mode the residual is the rounding of 4ζω·Wc(v, v) against b² (ε‖B Bᵀ‖ each), so 1e-13
// leaves a margin of 25 over the measured 3.7e-15 (the dense path: 5e-15). With inputs on the
// positions too this measure is meaningless: ω²·Wc(p, v) ≈ ω²b²/2 rounds to ε·ω² ≈ 1e-6‖B Bᵀ‖
// for any solver.
constexpr double kResidual800 = 1e-13;

TEST(Gram, ModalResidualAt800States) {
  const StateSpace modes = testing::random_modal_model(400, 5e-5, 50.0, 5e4, 2, 2, 23);
  Matrix B = modes.B();
  for (Eigen::Index k = 0; k < B.rows(); k += 2) B.row(k).setZero();
  const StateSpace sys(modes.A(), B, modes.C());
  const Matrix Wc = gram(sys, GramianType::controllability, GramMethod::modal);
  const Eigen::SparseMatrix<double> A = sys.A().sparseView();
  const Matrix Q = B * B.transpose();
  const Matrix AW = A * Wc;
  const double residual = (AW + AW.transpose() + Q).norm() / Q.norm();
  EXPECT_LE(residual, kResidual800);
  std::printf("800 states: relative residual %.3g\n", residual);
}

// Oracle: λᵢ + λⱼ = 0 makes the block equation singular (gram rejects such models first; the
// solver's own check): an undamped mode with itself (λ + λ̄ = 0, closed form) and a rigid mode
// with itself (double eigenvalue 0, Kronecker fallback), each named by its first state.
TEST(Gram, ModalLyapunovSingularPairNamesTheBlocks) {
  for (const double rigid : {0.0, 1.0}) {
    const Matrix marginal = rigid == 1.0 ? mode_block(0.0, 0.0) : mode_block(20.0, 0.0);
    const StateSpace sys = block_diagonal_model({mode_block(10.0, 0.01), marginal}, 0.0, 3);
    try {
      detail::modal_lyapunov(sys.A(), {2, 2}, sys.B(), false, false);
      FAIL() << "expected NumericalError";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("blocks at states 3 and 3"), std::string::npos)
          << e.what();
    }
  }
}

// Oracle: the definition of the block structure, on hand-made matrices.
TEST(Gram, ModalBlocksDetection) {
  Matrix A = Matrix::Zero(5, 5);
  A(0, 1) = 1.0;  // rigid mode [0 1; 0 0]
  A(2, 2) = -1.0;
  A(3, 4) = 1.0;
  A(4, 3) = -4.0;
  ASSERT_TRUE(modal_blocks(A).has_value());
  EXPECT_EQ(*modal_blocks(A), (std::vector<Eigen::Index>{2, 1, 2}));
  A(0, 4) = 1e-300;  // any nonzero outside the blocks
  EXPECT_FALSE(modal_blocks(A).has_value());
  const StateSpace coupled(A, Matrix::Ones(5, 1), Matrix::Ones(1, 5));
  EXPECT_THROW(gram(coupled, GramianType::controllability, GramMethod::modal), InvalidArgument);
}

TEST(Gram, UnstableThrowsNamingThePole) {
  try {
    gram(testing::single_mode(10.0, -0.1, 1.0, 1.0), GramianType::controllability);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unstable"), std::string::npos) << message;
    EXPECT_NE(message.find("pole 1±9.94987j"), std::string::npos) << message;
  }
  try {
    gram(testing::single_mode(0.0, 0.0, 1.0, 1.0), GramianType::observability);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("on the stability boundary"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace quell
