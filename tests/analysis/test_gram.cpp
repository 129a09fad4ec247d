// Gramians against closed forms and the Lyapunov residual.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "matrix_compare.hpp"
#include "modal_models.hpp"
#include "quell/analysis/gram.hpp"
#include "quell/base/error.hpp"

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
