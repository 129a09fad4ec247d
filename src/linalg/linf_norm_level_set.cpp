// L∞ norm by the two-step level-set iteration (Boyd & Balakrishnan, Systems & Control Letters 15,
// 1990; Bruinsma & Steinbuch, Systems & Control Letters 14, 1990): a lower bound from the gains
// at the pole frequencies, then the level set of the Hamiltonian at γ(1 + 2 tol) and the gains at
// the midpoints of its intervals, until the level set is empty. Discrete models through the
// bilinear transform z = (1 + s)/(1 − s), which maps the unit circle onto the imaginary axis.
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "linf_norm_checks.hpp"
#include "quell/linalg/brent_maximum.hpp"
#include "quell/linalg/eigenvalues.hpp"
#include "quell/linalg/hamiltonian_level_set.hpp"
#include "quell/linalg/hessenberg_frequency_response.hpp"
#include "quell/linalg/linf_norm.hpp"

namespace quell {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Each step at least doubles the number of correct digits near the peak (Boyd & Balakrishnan,
// Theorem 2); more steps than this mean spurious level-set frequencies.
constexpr int kMaxIterations = 64;

// A pole on the stability boundary by the test of quell/linalg/linf_norm.hpp: |Re λ| < 1000·ε +
// ε·max|λ| (continuous) or | |λ| − 1 | < 1000·ε (discrete).
std::optional<Complex> boundary_pole(const ComplexVector& poles, double Ts) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double largest = poles.size() == 0 ? 0.0 : poles.cwiseAbs().maxCoeff();
  for (const Complex lambda : poles) {
    const double distance = Ts == 0.0 ? std::abs(lambda.real()) : std::abs(std::abs(lambda) - 1.0);
    if (distance < 1000 * eps + (Ts == 0.0 ? eps * largest : 0.0)) return lambda;
  }
  return std::nullopt;
}

struct Continuous {
  Matrix A, B, C, D;
};

// G_c(s) = G_d((1 + s)/(1 − s)): A_c = (A + I)⁻¹(A − I), B_c = √2 (A + I)⁻¹B,
// C_c = √2 C (A + I)⁻¹, D_c = D − C (A + I)⁻¹ B. A stable discrete A has no eigenvalue at −1.
Continuous bilinear(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D) {
  const Matrix I = Matrix::Identity(A.rows(), A.cols());
  const Eigen::PartialPivLU<Matrix> lu(A + I);
  const Matrix AiB = lu.solve(B);
  const Matrix CAi = C * lu.inverse();
  return {lu.solve(A - I), std::numbers::sqrt2 * AiB, std::numbers::sqrt2 * CAi, D - C * AiB};
}

// σ_max(G(jω)) of one continuous model (not thread-safe: one object per call of the norm).
class Gain {
 public:
  explicit Gain(const Continuous& sys) : sys_(sys), response_(sys.A, sys.B, sys.C) {}
  double operator()(double w) const {
    if (std::isinf(w)) return sigma_max(sys_.D.cast<Complex>());
    return sigma_max(response_(Complex(0.0, w)) + sys_.D);
  }

 private:
  static double sigma_max(const ComplexMatrix& G) {
    return G.size() == 0 ? 0.0 : Eigen::JacobiSVD<ComplexMatrix>(G).singularValues()(0);
  }
  const Continuous& sys_;
  HessenbergFrequencyResponse response_;
};

struct Peak {
  double value, frequency;
  double lower = 0.0, upper = 0.0;  // the level-set interval the frequency was found in, if any
};

// max(σ_max(D), σ_max(G(0)), σ_max(G(jω_k))) over ω_k = |Im λ_k| and √(Im² λ_k − Re² λ_k) (the
// peak of a single mode with that pole) for complex poles, |λ_k| for real ones: the starting lower
// bound of Bruinsma & Steinbuch, with every pole instead of one.
Peak initial_lower_bound(const ComplexVector& poles, const Gain& gain) {
  Peak best{gain(kInfinity), kInfinity};
  const auto consider = [&](double w) {
    if (const double value = gain(w); value > best.value) best = {value, w};
  };
  consider(0.0);
  for (const Complex lambda : poles) {
    const double re = lambda.real(), im = std::abs(lambda.imag());
    if (im == 0.0) consider(std::abs(re));
    if (im == 0.0) continue;
    consider(im);
    if (im > std::abs(re)) consider(std::sqrt((im - re) * (im + re)));
  }
  return best;
}

Peak continuous_peak(const Continuous& sys, const ComplexVector& poles, double tol) {
  const Gain gain(sys);
  Peak best = initial_lower_bound(poles, gain);
  // G ≡ 0 at every test frequency: a level just above 0 finds where it is not.
  constexpr double kSmallestLevel = 1e-100;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const double gamma = std::max((1 + 2 * tol) * best.value, kSmallestLevel);
    const std::vector<double> level = level_set_frequencies(sys.A, sys.B, sys.C, sys.D, gamma);
    Peak next = best;
    for (std::size_t i = 0; i + 1 < level.size(); ++i) {
      const double mid = 0.5 * (level[i] + level[i + 1]);
      if (const double value = gain(mid); value > next.value)
        next = {value, mid, level[i], level[i + 1]};
    }
    if (next.value <= best.value) break;  // empty level set, or only spurious crossings
    best = next;
  }
  if (best.upper <= best.lower) return best;
  const auto refined = brent_maximum([&](double w) { return gain(w); }, best.lower, best.upper);
  if (refined.value > best.value) best = {refined.value, refined.x};
  return best;
}

}  // namespace

PeakGain linf_norm_level_set(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                             double Ts, double tol) {
  linalg_detail::require_linf_arguments("linf_norm_level_set", A, B, C, D, Ts, tol);
  if (B.cols() == 0 || C.rows() == 0) return {0.0, 0.0, PeakGainMethod::level_set};
  const ComplexVector poles = eigenvalues(A, "linf_norm_level_set", "A");
  if (const auto boundary = boundary_pole(poles, Ts))
    return {kInfinity, Ts == 0.0 ? std::abs(boundary->imag()) : std::abs(std::arg(*boundary)) / Ts,
            PeakGainMethod::level_set};
  if (Ts == 0.0) {
    const Peak peak = continuous_peak({A, B, C, D}, poles, tol);
    return {peak.value, peak.frequency, PeakGainMethod::level_set};
  }
  // s = (z − 1)/(z + 1) maps the poles as the bilinear transform maps A.
  const ComplexVector mapped = (poles.array() - 1.0) / (poles.array() + 1.0);
  const Peak peak = continuous_peak(bilinear(A, B, C, D), mapped, tol);
  return {peak.value, 2.0 * std::atan(peak.frequency) / Ts, PeakGainMethod::level_set};
}

}  // namespace quell
