// Level set of σ(G(jω)) at γ as the imaginary-axis eigenvalues of the Hamiltonian H(γ) (Boyd,
// Balakrishnan & Kabamba 1989, Theorem 1), the eigenvalues by SLICOT MB03XD (Benner, Mehrmann &
// Xu, Numer. Math. 78, 1998), LAPACK DGEEV when its periodic QR fails.
#include "quell/linalg/hamiltonian_level_set.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "fortran.hpp"
#include "matrix_checks.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/balance.hpp"
#include "quell/linalg/eigenvalues.hpp"

namespace quell {
namespace {

using fortran::fint;

// λ is on the imaginary axis when |Re λ| ≤ kImaginaryAxisTol·|λ|. MB03XD returns a simple
// imaginary pair with Re λ = 0 exactly (a real negative eigenvalue of the squared Hamiltonian);
// a crossing that is a near-double eigenvalue (γ within rounding of a local peak) moves by about
// √ε relative, hence a tolerance well above ε, and below the damping ratio of any structure
// quell models (ζ ≥ 1e-6), so that the eigenvalues near A's poles are not mistaken for crossings.
constexpr double kImaginaryAxisTol = 1e-8;

struct Hamiltonian {
  Matrix A, G, Q;  // H = [A G; Q −Aᵀ]
};

Hamiltonian hamiltonian(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                        double gamma) {
  const Eigen::Index m = B.cols(), p = C.rows();
  const double g2 = gamma * gamma;
  // −R = γ²I − DᵀD and −S = γ²I − DDᵀ are positive definite for γ > σ_max(D).
  const Eigen::LLT<Matrix> minus_R(g2 * Matrix::Identity(m, m) - D.transpose() * D);
  const Eigen::LLT<Matrix> minus_S(g2 * Matrix::Identity(p, p) - D * D.transpose());
  require<NumericalError>(minus_R.info() == Eigen::Success && minus_S.info() == Eigen::Success,
                          "level_set_frequencies: gamma = {:.17g} is not above sigma_max(D) to "
                          "working precision",
                          gamma);
  const Matrix RinvBt = minus_R.solve(B.transpose());  // −R⁻¹Bᵀ
  Hamiltonian H;
  H.A = A + RinvBt.transpose() * D.transpose() * C;  // A − B R⁻¹ Dᵀ C
  H.G = gamma * B * RinvBt;                          // −γ B R⁻¹ Bᵀ
  H.Q = -gamma * C.transpose() * minus_S.solve(C);   // γ Cᵀ S⁻¹ C
  return H;
}

// The n eigenvalues of H with Im λ ≥ 0 (of each real pair, the positive one) by MB03XD; empty
// when its periodic QR does not converge.
std::vector<Complex> mb03xd_eigenvalues(const Hamiltonian& H) {
  const fint n = fint(H.A.rows()), ld = std::max<fint>(1, n), one = 1;
  Matrix a = H.A, qg(n, n + 1), t(ld, ld);
  for (fint j = 0; j < n; ++j)
    for (fint i = 0; i < n; ++i) {
      if (i >= j) qg(i, j) = H.Q(i, j);
      if (i <= j) qg(i, j + 1) = H.G(i, j);
    }
  Vector wr(ld), wi(ld), scale(ld);
  fint ilo = 0, info = 0;
  double unused = 0.0;
  const fint ldwork = std::max<fint>(2, 7 * n + n * n) + 64 * n;
  Vector dwork(ldwork);
  fortran::clear_argument_error();
  mb03xd_("B", "E", "N", "N", &n, a.data(), &ld, qg.data(), &ld, t.data(), &ld, &unused, &one,
          &unused, &one, &unused, &one, &unused, &one, wr.data(), wi.data(), &ilo, scale.data(),
          dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  if (fortran::check_argument_error("MB03XD", info) != 0) return {};
  std::vector<Complex> values(static_cast<std::size_t>(n));
  for (fint k = 0; k < n; ++k) values[std::size_t(k)] = Complex(wr(k), wi(k));
  return values;
}

// All 2n eigenvalues of H by DGEEV (throws NumericalError when its QR fails too).
std::vector<Complex> dgeev_eigenvalues(const Hamiltonian& H) {
  const Eigen::Index n = H.A.rows();
  Matrix M(2 * n, 2 * n);
  M << H.A, H.G, H.Q, -H.A.transpose();
  const ComplexVector values = eigenvalues(M, "level_set_frequencies", "the Hamiltonian H(gamma)");
  return {values.begin(), values.end()};
}

void require_arguments(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                       double gamma) {
  constexpr const char* routine = "level_set_frequencies";
  const Eigen::Index n = A.rows();
  linalg_detail::require_square(routine, "A", A);
  linalg_detail::require_shape(routine, "B", B, n, B.cols());
  linalg_detail::require_shape(routine, "C", C, C.rows(), n);
  linalg_detail::require_shape(routine, "D", D, C.rows(), B.cols());
  for (const auto& [name, M] : {std::pair{"A", &A}, {"B", &B}, {"C", &C}, {"D", &D}})
    linalg_detail::require_finite(routine, name, *M);
  const double sigma_D = D.size() == 0 ? 0.0 : Eigen::JacobiSVD<Matrix>(D).singularValues()(0);
  require(std::isfinite(gamma) && gamma > sigma_D,
          "level_set_frequencies: gamma must be finite and above sigma_max(D) = {:.17g}, got {}",
          sigma_D, gamma);
}

}  // namespace

std::vector<double> level_set_frequencies(const Matrix& A, const Matrix& B, const Matrix& C,
                                          const Matrix& D, double gamma) {
  require_arguments(A, B, C, D, gamma);
  if (A.rows() == 0) return {};
  const Vector d = balancing_scales(A);
  const Hamiltonian H =
      hamiltonian(d.cwiseInverse().asDiagonal() * A * d.asDiagonal(),
                  d.cwiseInverse().asDiagonal() * B, C * d.asDiagonal(), D, gamma);
  std::vector<Complex> values = mb03xd_eigenvalues(H);
  if (values.empty()) values = dgeev_eigenvalues(H);
  std::vector<double> frequencies;
  for (const Complex lambda : values)
    if (std::abs(lambda.real()) <= kImaginaryAxisTol * std::abs(lambda) && lambda.imag() >= 0.0)
      frequencies.push_back(lambda.imag());
  std::sort(frequencies.begin(), frequencies.end());
  frequencies.erase(std::unique(frequencies.begin(), frequencies.end()), frequencies.end());
  return frequencies;
}

}  // namespace quell
