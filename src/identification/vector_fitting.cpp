// Vector fitting with relaxation (Gustavsen & Semlyen, IEEE Trans. Power Delivery 14(3), 1999,
// §3–4; Gustavsen, IEEE Trans. Power Delivery 21(3), 2006, eqs. 6–9) solved response by response
// with one QR each (Deschrijver et al., IEEE MWCL 18(6), 2008, eq. 8): only the rows of each R
// that hold the common σ unknowns are stacked and solved; σ's zeros by LAPACK DGEEV.
#include "quell/identification/vector_fitting.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/linalg/eigenvalues.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// σ's constant d̃ below this (the relaxation scales σ to about 1 on average) means the relaxed
// problem lost it; Gustavsen (2006, §III) then solves again with d̃ fixed (here at 1).
constexpr double kSigmaConstantFloor = 1e-8;
// Inverse-magnitude weights are capped at 1/(this × the response's largest magnitude): an H1
// estimate is 0 where nothing excited it (DC of mean-removed segments).
constexpr double kMagnitudeFloor = 1e-6;
// The starting poles' damping: a = −β/100 ± jβ (Gustavsen & Semlyen 1999, §4).
constexpr double kStartingDampingRatio = 0.01;

void require_data(const Vector& w, const std::vector<ComplexMatrix>& response,
                  const VectorFittingOptions& options) {
  require(options.order >= 1, "vector fitting: order must be >= 1, got {}", options.order);
  require(std::isfinite(options.Ts) && options.Ts >= 0.0,
          "vector fitting: Ts must be >= 0 (0: continuous), got {}", options.Ts);
  require(options.max_iterations >= 1, "vector fitting: max_iterations must be >= 1, got {}",
          options.max_iterations);
  require(options.tolerance > 0.0, "vector fitting: tolerance must be > 0, got {}",
          options.tolerance);
  require(Index(response.size()) == w.size(),
          "vector fitting: {} frequencies but {} responses, expected one response per frequency",
          w.size(), response.size());
  require(w.size() >= options.order + 1,
          "vector fitting: {} frequencies are too few for order {}, expected at least {}", w.size(),
          options.order, options.order + 1);
  require(w.allFinite() && w(0) >= 0.0, "vector fitting: frequencies must be finite and >= 0");
  for (Index k = 1; k < w.size(); ++k)
    require(w(k) > w(k - 1), "vector fitting: frequencies must ascend, w({}) = {} after {}", k,
            w(k), w(k - 1));
  const double nyquist = std::numbers::pi / options.Ts;
  require(options.Ts == 0.0 || w(w.size() - 1) <= nyquist * (1 + 1e-12),
          "vector fitting: frequency {} rad/s is above the Nyquist frequency pi/Ts = {} rad/s",
          w(w.size() - 1), nyquist);
  const Index p = response[0].rows(), m = response[0].cols();
  require(p >= 1 && m >= 1, "vector fitting: the responses are empty ({}x{})", p, m);
  for (std::size_t k = 0; k < response.size(); ++k) {
    require(response[k].rows() == p && response[k].cols() == m,
            "vector fitting: response {} is {}x{}, expected {}x{} as response 0", k,
            response[k].rows(), response[k].cols(), p, m);
    require(response[k].allFinite(), "vector fitting: response {} (at {} rad/s) is not finite", k,
            w(Index(k)));
  }
}

// x = jω, or e^{jωTs} when discrete.
ComplexVector evaluation_points(const Vector& w, double Ts) {
  const ComplexVector jw = w.cast<Complex>() * Complex(0.0, 1.0);
  return Ts > 0.0 ? ComplexVector((jw.array() * Ts).exp()) : jw;
}

// [φ, 1]: the basis with a constant column when `constant` (the d of the fit, σ's d̃).
ComplexMatrix with_constant(const ComplexMatrix& phi, bool constant) {
  ComplexMatrix M(phi.rows(), phi.cols() + (constant ? 1 : 0));
  M.leftCols(phi.cols()) = phi;
  if (constant) M.col(phi.cols()).setOnes();
  return M;
}

// The responses as columns: column i + p·j holds entry (i, j) at every frequency.
ComplexMatrix response_columns(const std::vector<ComplexMatrix>& response) {
  const Index p = response[0].rows(), m = response[0].cols();
  ComplexMatrix F(Index(response.size()), p * m);
  for (std::size_t k = 0; k < response.size(); ++k)
    F.row(Index(k)) = response[k].reshaped().transpose();
  return F;
}

// The weight of each sample in the least-squares problems: 1, or 1/|f| (relative error; a sample
// below kMagnitudeFloor of its response's largest counts as that floor).
Matrix sample_weights(const ComplexMatrix& F, VectorFittingWeight weight) {
  if (weight == VectorFittingWeight::uniform) return Matrix::Ones(F.rows(), F.cols());
  Matrix W = F.cwiseAbs();
  for (Index c = 0; c < W.cols(); ++c) {
    const double floor =
        std::max(kMagnitudeFloor * W.col(c).maxCoeff(), std::numeric_limits<double>::min());
    W.col(c) = W.col(c).cwiseMax(floor).cwiseInverse();
  }
  return W;
}

ComplexMatrix weighted(const ComplexMatrix& F, const Matrix& W) {
  return (F.array() * W.cast<Complex>().array()).matrix();
}

ComplexVector starting_poles(const Vector& w, Index order, double Ts) {
  const double lo = w(0), hi = w(w.size() - 1);
  const Index pairs = order / 2;
  ComplexVector a(order);
  for (Index k = 0; k < pairs; ++k) {
    const double beta = lo + (double(k) + 0.5) * (hi - lo) / double(pairs);
    a(2 * k) = Complex(-kStartingDampingRatio * beta, beta);
    a(2 * k + 1) = std::conj(a(2 * k));
  }
  if (order % 2 == 1) a(order - 1) = -(lo + hi) / 2;
  return Ts > 0.0 ? ComplexVector((a.array() * Ts).exp()) : a;
}

// φₙ(x): 1/(x − a) for a real pole; 1/(x − a) + 1/(x − ā) and j/(x − a) − j/(x − ā) for a pair
// (a, ā), so that real coefficients c′, c″ stand for the residue c′ + jc″ and its conjugate.
ComplexMatrix basis(const ComplexVector& x, const ComplexVector& a) {
  ComplexMatrix phi(x.size(), a.size());
  for (Index n = 0; n < a.size(); ++n) {
    const ComplexVector p = (x.array() - a(n)).inverse();
    if (a(n).imag() == 0.0) {
      phi.col(n) = p;
      continue;
    }
    const ComplexVector q = (x.array() - std::conj(a(n))).inverse();
    phi.col(n) = p + q;
    phi.col(n + 1) = Complex(0.0, 1.0) * (p - q);
    ++n;
  }
  return phi;
}

// [Re M; Im M]: the complex equations as real ones for real unknowns.
Matrix real_rows(const ComplexMatrix& M) {
  Matrix real(2 * M.rows(), M.cols());
  real << M.real(), M.imag();
  return real;
}

// A (real, block diagonal) and b with cᵀ(xI − A)⁻¹b = Σₙ cₙ φₙ(x): a for a real pole (b = 1),
// [α β; −β α] for a pair α ± jβ (b = [2, 0]).
std::pair<Matrix, Vector> real_realization(const ComplexVector& a) {
  const Index N = a.size();
  Matrix A = Matrix::Zero(N, N);
  Vector b = Vector::Zero(N);
  for (Index n = 0; n < N; ++n) {
    if (a(n).imag() == 0.0) {
      A(n, n) = a(n).real();
      b(n) = 1.0;
      continue;
    }
    A.block<2, 2>(n, n) << a(n).real(), a(n).imag(), -a(n).imag(), a(n).real();
    b(n) = 2.0;
    ++n;
  }
  return {A, b};
}

// The least-squares solution of M z ≈ rhs with the columns of M scaled to unit norm first (the
// basis columns differ by orders of magnitude near lightly damped poles).
Matrix scaled_least_squares(const Matrix& M, const Matrix& rhs) {
  Vector scale = M.colwise().norm().transpose();
  for (double& s : scale) s = s > 0.0 ? 1.0 / s : 1.0;
  const Matrix solution = (M * scale.asDiagonal()).colPivHouseholderQr().solve(rhs);
  return scale.asDiagonal() * solution;
}

// σ's coefficients [c̃; d̃] from σ f ≈ Σ cₙ φₙ + d over every response: each response's equations
// reduced by its own QR to the rows of its R that hold the common unknowns (Deschrijver et al.);
// relaxed (d̃ free, the rows weighted by ‖F‖/K and Re Σₖ σ(xₖ) = K) or with d̃ = 1.
Vector sigma_coefficients(const ComplexMatrix& phi, const ComplexMatrix& F, const Matrix& W,
                          bool feedthrough, bool relaxed) {
  const Index K = phi.rows(), N = phi.cols();
  const ComplexMatrix own = with_constant(phi, feedthrough), sigma = with_constant(phi, relaxed);
  const Index nf = own.cols(), ns = sigma.cols();
  const double scale = weighted(F, W).norm() / double(K);
  Matrix stacked(F.cols() * ns, ns + 1);
  for (Index c = 0; c < F.cols(); ++c) {
    ComplexMatrix M(K, nf + ns + 1);
    M.leftCols(nf) = own;
    M.middleCols(nf, ns) = -(F.col(c).asDiagonal() * sigma);
    M.col(nf + ns) = relaxed ? ComplexVector(ComplexVector::Zero(K)) : ComplexVector(F.col(c));
    Matrix rows(2 * K + (relaxed ? 1 : 0), nf + ns + 1);
    rows.topRows(2 * K) = real_rows(W.col(c).asDiagonal() * M);
    if (relaxed) {
      rows.row(2 * K).setZero();
      rows.block(2 * K, nf, 1, ns) = scale * sigma.colwise().sum().real();
      rows(2 * K, nf + ns) = scale * double(K);
    }
    const Eigen::HouseholderQR<Matrix> qr(rows);
    stacked.middleRows(c * ns, ns) =
        qr.matrixQR().block(nf, nf, ns, ns + 1).triangularView<Eigen::Upper>();
  }
  Vector coefficients = Vector::Ones(N + 1);
  coefficients.head(ns) = scaled_least_squares(stacked.leftCols(ns), stacked.col(ns));
  return coefficients;
}

// Unstable poles reflected into the stable region (a pair stays a pair).
Complex stable(Complex a, bool discrete) {
  if (discrete) return std::abs(a) > 1.0 ? 1.0 / std::conj(a) : a;
  return a.real() > 0.0 ? Complex(-a.real(), a.imag()) : a;
}

// The zeros of σ (eig(A − b c̃ᵀ/d̃)), made stable: the next poles.
ComplexVector relocated_poles(const ComplexVector& x, const ComplexMatrix& F, const Matrix& W,
                              const ComplexVector& a, bool feedthrough, bool discrete) {
  const ComplexMatrix phi = basis(x, a);
  Vector sigma = sigma_coefficients(phi, F, W, feedthrough, true);
  const Index N = a.size();
  if (std::abs(sigma(N)) < kSigmaConstantFloor)
    sigma = sigma_coefficients(phi, F, W, feedthrough, false);
  const auto [A, b] = real_realization(a);
  const Matrix zeros_of_sigma = A - b * sigma.head(N).transpose() / sigma(N);
  ComplexVector next = eigenvalues(zeros_of_sigma, "vector fitting", "A - b c'/d (zeros of sigma)");
  for (Complex& z : next) z = stable(z, discrete);
  return next;
}

// The largest distance of a pole of `to` from the nearest pole of `from`, relative to its size.
double largest_relative_move(const ComplexVector& from, const ComplexVector& to) {
  double move = 0.0;
  for (const Complex& t : to) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Complex& f : from)
      nearest = std::min(nearest, std::abs(t - f) / std::max({std::abs(t), std::abs(f),
                                                              std::numeric_limits<double>::min()}));
    move = std::max(move, nearest);
  }
  return move;
}

// The fitted model: per input j an N-state block (A, b), C holding the residue coefficients of
// the responses of input j, D their constants.
StateSpace realization(const ComplexVector& a, const Matrix& coefficients, Index p, Index m,
                       double Ts, bool feedthrough) {
  const Index N = a.size();
  const auto [A0, b0] = real_realization(a);
  Matrix A = Matrix::Zero(N * m, N * m), B = Matrix::Zero(N * m, m), C(p, N * m),
         D = Matrix::Zero(p, m);
  for (Index j = 0; j < m; ++j) {
    A.block(N * j, N * j, N, N) = A0;
    B.block(N * j, j, N, 1) = b0;
    for (Index i = 0; i < p; ++i) {
      C.block(i, N * j, 1, N) = coefficients.col(i + p * j).head(N).transpose();
      if (feedthrough) D(i, j) = coefficients(N, i + p * j);
    }
  }
  return StateSpace(A, B, C, D, Ts);
}

}  // namespace

VectorFittingResult vector_fitting(const Vector& w, const std::vector<ComplexMatrix>& response,
                                   const VectorFittingOptions& options) {
  require_data(w, response, options);
  const bool discrete = options.Ts > 0.0;
  const ComplexVector x = evaluation_points(w, options.Ts);
  const ComplexMatrix F = response_columns(response);
  const Matrix W = sample_weights(F, options.weight);
  VectorFittingResult result{.model = StateSpace::gain(Matrix::Zero(1, 1)),
                             .poles = starting_poles(w, options.order, options.Ts)};
  while (!result.converged && result.iterations < options.max_iterations) {
    const ComplexVector next =
        relocated_poles(x, F, W, result.poles, options.feedthrough, discrete);
    result.converged = largest_relative_move(result.poles, next) <= options.tolerance;
    result.poles = next;
    ++result.iterations;
  }
  const ComplexMatrix own = with_constant(basis(x, result.poles), options.feedthrough);
  Matrix coefficients(own.cols(), F.cols());
  for (Eigen::Index c = 0; c < F.cols(); ++c)
    coefficients.col(c) = scaled_least_squares(real_rows(W.col(c).asDiagonal() * own),
                                               real_rows(weighted(F.col(c), W.col(c))));
  const double misfit = (F - own * coefficients.cast<Complex>()).norm();
  result.rms_error = misfit / std::sqrt(double(F.size()));
  result.relative_error = F.norm() > 0.0 ? misfit / F.norm() : 0.0;
  result.model = realization(result.poles, coefficients, response[0].rows(), response[0].cols(),
                             options.Ts, options.feedthrough);
  return result;
}

}  // namespace quell
