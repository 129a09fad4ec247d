// Hankel singular values and balanced realizations against GNU Octave's hsvd (a second
// implementation: SLICOT AB13AD) and the balanced Lyapunov equations (residuals).
#include <gtest/gtest.h>

#include <cmath>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/reduction/balreal.hpp"
#include "quell_test/modal_models.hpp"
#include "quell_test/thesis_models.hpp"

namespace quell {
namespace {

// The agreement with Octave: relative, per HSV.
constexpr double kOctaveAgreement = 1e-8;
// Distance from balanced, entries relative to √(σᵢσⱼ): rounding times the condition of the
// square-root factors (≈ 1e-12 measured on the thesis models).
constexpr double kBalanced = 1e-9;

// GNU Octave 7.3.0, control package 3.5 (Debian octave-control):
//   pkg load control
//   m = jsondecode(fileread("examples/cantilever/cantilever.json"));
//   printf("%.17g\n", hsvd(ss(m.A, m.B, m.C, m.D)));
const double kCantileverOctaveHsv[] = {
    5.1248751404796415,     5.1243626785899252,     0.55312615995917647,    0.55307085010971346,
    0.1169238602312808,     0.11691216843062702,    0.022694343199034107,   0.022692073878544449,
    0.0097025440730913026,  0.0097015739368230425,  0.0091929437418930508,  0.0091920245641056841,
    0.0065365751300432802,  0.0065359215104699459,  0.0036424037116247619,  0.0036420394897521704,
    0.0034356504603722392,  0.0034353069139825758,  0.0012938090159449512,  0.0012936796612106163,
    0.0012832382370310041,  0.0012831099063502893,  0.0010917558548184957,  0.0010916466335831861,
    0.0010799862516789811,  0.0010798783159088592,  0.00067526850957571227, 0.00067520098792971789,
    0.00040828303695076689, 0.00040824221473827812, 0.00035097796592462673, 0.00035094285616709206,
    0.00034141330241918664, 0.0003413791795111542,  0.00028499509664653666, 0.00028496659856268498,
    0.00023471436513942246, 0.000234690895042365,   0.00012418540899653777, 0.00012417299105347049};

// Oracle: Octave's hsvd on the same file (stored above).
TEST(Balreal, CantileverHsvMatchOctave) {
  for (const GramMethod method : {GramMethod::modal, GramMethod::dense}) {
    const Vector hsv = hsvd(testing::cantilever(), method);
    ASSERT_EQ(hsv.size(), 40);
    for (Eigen::Index k = 0; k < 40; ++k)
      EXPECT_NEAR(hsv(k) / kCantileverOctaveHsv[k], 1.0, kOctaveAgreement) << "HSV " << k + 1;
  }
}

// Oracle: T⁻¹WcT⁻ᵀ = TᵀWoT = Σ (recomputed from the Gramians), the Lyapunov residuals of the
// balanced model with Σ, and T⁻¹T = I.
TEST(Balreal, CantileverIsBalanced) {
  const StateSpace sys = testing::cantilever();
  const BalancedRealization bal = balreal(sys);
  EXPECT_LE(bal.balance_error, kBalanced);
  EXPECT_TRUE(testing::matrices_near(bal.Tinv * bal.T, Matrix::Identity(40, 40), 1e-9));
  const Matrix S = bal.hsv.asDiagonal();
  const Matrix& A = bal.sys.A();
  const Matrix Rc = A * S + S * A.transpose() + bal.sys.B() * bal.sys.B().transpose();
  const Matrix Ro = A.transpose() * S + S * A + bal.sys.C().transpose() * bal.sys.C();
  const double scale = 2 * (A * S).norm();
  EXPECT_LE(Rc.norm() / scale, kBalanced);
  EXPECT_LE(Ro.norm() / scale, kBalanced);
  EXPECT_TRUE(testing::matrices_near(bal.balanced_wc_diagonal, bal.hsv, kBalanced));
  EXPECT_TRUE(testing::matrices_near(bal.balanced_wo_diagonal, bal.hsv, kBalanced));
  EXPECT_EQ(bal.sys.input_names(), sys.input_names());
  // Unbalanced diagonals of the thesis's Fig. 3.9: Wc(2k−1) = b²/(4ζω³) to O(ζ) for mode k.
  const double omega1 = std::sqrt(-sys.A()(1, 0));
  const double b1 = sys.B()(1, 0);
  EXPECT_NEAR(bal.wc_diagonal(0) / (b1 * b1 / (4 * 5e-5 * std::pow(omega1, 3))), 1.0, 1e-3);
}

// Oracle: σ of a modal model with Gramians spanning 1e-15..1e0 (ω from 1 to 1e5 rad/s):
// the balanced Lyapunov residuals and the modal and dense paths against each other.
TEST(Balreal, WideGramianSpan) {
  Vector omega(25);
  for (Eigen::Index k = 0; k < 25; ++k) omega(k) = std::pow(10.0, 5.0 * double(k) / 24.0);
  const StateSpace base = testing::random_modal_model(25, 5e-5, 1.0, 1e5, 2, 2, 5);
  Matrix B = base.B();
  for (Eigen::Index k = 0; k < B.rows(); k += 2) B.row(k).setZero();  // inputs act as forces
  const StateSpace sys = testing::modal_model(omega, 5e-5, B, base.C());
  const BalancedRealization bal = balreal(sys);
  const Matrix Wc = gram(sys, GramianType::controllability);
  EXPECT_LE(Wc.diagonal().minCoeff() / Wc.diagonal().maxCoeff(), 1e-14);
  EXPECT_LE(bal.balance_error, kBalanced);
  const Vector dense = hsvd(sys, GramMethod::dense);
  for (Eigen::Index k = 0; k < dense.size(); ++k)
    EXPECT_NEAR(bal.hsv(k) / dense(k), 1.0, 1e-8) << k;
}

TEST(Balreal, RejectsRigidAndNonMinimal) {
  EXPECT_THROW(hsvd(testing::single_mode(0.0, 0.0, 1.0, 1.0)), InvalidArgument);
  // Oracle: a second mode with B = 0 has σ = 0 (uncontrollable).
  Matrix B(4, 1), C(1, 4);
  B << 0, 1, 0, 0;
  C << 1, 0, 1, 0;
  Vector omega(2);
  omega << 10.0, 20.0;
  const StateSpace sys = testing::modal_model(omega, 0.01, B, C);
  EXPECT_NEAR(hsvd(sys)(3), 0.0, 1e-14);
  EXPECT_THROW(balreal(sys), NumericalError);
  const BalancedRealization minimal = minimal_balreal(sys);
  EXPECT_EQ(minimal.sys.nx(), 2);
  EXPECT_EQ(minimal.hsv.size(), 4);
}

}  // namespace
}  // namespace quell
