// H∞ norm of a modal model by a certified frequency search: the gain at every mode's peak
// frequency (the single-mode peak √(ω_d² − σ²) of a pole σ + jω_d), the best refined by golden
// section, then a grid over [0, ∞) refined until a proven upper bound of σ_max(G(jω)) between
// grid points stays within the tolerance of the best gain found — the certified-sweep idea of
// Boyd & Balakrishnan's bisection (Math. Control Signals Systems 2, 1989, §2) made cheap by the
// pole–residue form G(s) = D + Σ_i r_i/(s − λ_i) (Kailath, Linear Systems, §6.2). On an interval
// [c − h, c + h], by Taylor's theorem with the exact remainder of each term,
//   G(jω) = G(jc) + (ω − c) G'(jc) + Σ_i r_i t²/(u_i²(u_i + t)),  t = j(ω − c), u_i = jc − λ_i,
// and σ_max of the affine part is convex in ω, so its maximum is at an end point:
//   σ_max(G) ≤ max_± σ_max(G(jc) ± h G'(jc)) + Σ_i ‖r_i‖ h²/(|u_i|² d_i),
// d_i = min over the interval of |jω − λ_i|. A pole λ_j of a dense block (the reduced model of an
// error system) that nearly cancels a modal pole λ_i (r_j ≈ −r_i) is bounded as a pair,
// (r_i + r_j)/(s − λ_i) + r_j δ/((s − λ_i)(s − λ_j)), δ = λ_j − λ_i, whose remainder is small.
// Values are evaluated by quell::ModalFrequencyResponse (and quell::HessenbergFrequencyResponse
// for the dense blocks); the residues serve only the bound and G'.
#include "modal_hinf_norm.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "least_stable_pole.hpp"
#include "quell/analysis/modal_frequency_response.hpp"
#include "quell/linalg/golden_section.hpp"
#include "quell/linalg/hessenberg_frequency_response.hpp"

namespace quell::detail {
namespace {

using Index = Eigen::Index;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// Dense diagonal blocks up to this total order are evaluated by a Hessenberg form (O(r²) per
// frequency) and bounded through their eigendecomposition; larger ones take the general path.
constexpr Index kMaxDenseOrder = 64;
// The grid certifies value·(1 + max(tol, kCertificateTol)): below 1e-9 the bound is dominated by
// the rounding of G at a lightly damped peak (ε/ζ ≈ 4e-12 for ζ = 5e-5) times the grid's
// refinement, and the count of intervals grows as log(1/tol) per peak only.
constexpr double kCertificateTol = 1e-9;
// Grid intervals evaluated at most (each costs O(n·p·m)); beyond, upper_bound is the largest
// bound of the intervals left, still proven, but looser.
constexpr Index kMaxIntervals = 200000;
// A 2×2 block whose real poles agree to this relative distance has residues that cancel to
// working precision (a double pole): the general path takes it.
constexpr double kDoublePoleTol = 1e-8;
// Eigenvectors of a dense block with a condition number above this give residues too inaccurate
// for the bound.
constexpr double kMaxEigenvectorCondition = 1e10;
// A dense pole is bounded together with the nearest modal pole when within this many of its
// half-bandwidths |Re λ|.
constexpr double kPairRadius = 10.0;
// Candidate peaks within this fraction of the largest are refined by golden section (the grid
// finds and refines any other that matters).
constexpr double kRefineFraction = 0.9;
constexpr Index kMaxRefined = 16;
// Relative bracket of the golden-section refinement: the gain is flat at a peak, so its value is
// then exact to rounding.
constexpr double kPeakFrequencyTol = 1e-13;

// Diagonal blocks of A: the indices of 1×1 and 2×2 blocks and those of the larger (dense) ones.
struct BlockStructure {
  std::vector<Index> modal, dense;
};

// Splits A at every j with no entry coupling indices < j to indices ≥ j.
std::optional<BlockStructure> block_structure(const Matrix& A) {
  const Index n = A.rows();
  std::vector<Index> reach(std::size_t(n), 0);  // the farthest index coupled to i, by row or column
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i)
      if (A(i, j) != 0.0) {
        reach[std::size_t(i)] = std::max(reach[std::size_t(i)], j);
        reach[std::size_t(j)] = std::max(reach[std::size_t(j)], i);
      }
  BlockStructure blocks;
  Index start = 0, farthest = 0;
  for (Index i = 0; i < n; ++i) {
    farthest = std::max(farthest, reach[std::size_t(i)]);
    if (farthest > i) continue;
    auto& target = i - start + 1 <= 2 ? blocks.modal : blocks.dense;
    for (Index k = start; k <= i; ++k) target.push_back(k);
    start = i + 1;
  }
  if (blocks.modal.empty() || Index(blocks.dense.size()) > kMaxDenseOrder) return std::nullopt;
  return blocks;
}

StateSpace part(const StateSpace& sys, const std::vector<Index>& states, const Matrix& D) {
  return StateSpace(sys.A()(states, states), sys.B()(states, Eigen::all),
                    sys.C()(Eigen::all, states), D);
}

// G(s) = D + Σ_i residue.col(i)/(s − pole(i)), residues vec(p×m) column-major.
struct PoleResidues {
  std::vector<Complex> pole;
  std::vector<ComplexVector> residue;
  std::vector<double> norm;  // ‖r_i‖_F ≥ ‖r_i‖₂
  Index modal = 0;           // poles 0..modal−1 are the modal blocks', the rest the dense ones'

  void add(Complex lambda, ComplexVector r) {
    pole.push_back(lambda);
    norm.push_back(r.norm());
    residue.push_back(std::move(r));
  }
};

// (s R1 + R0)/(s² − t s + d) = r/(s − μ) + r̄/(s − μ̄) with r = (μ R1 + R0)/(μ − μ̄), or two real
// poles; (R0)/(s − t) for a 1×1 block. False for a double real pole.
bool add_modal_terms(const ModalFrequencyResponse& response, PoleResidues& out) {
  for (std::size_t k = 0; k < response.terms().size(); ++k) {
    const ModalTerm& term = response.terms()[k];
    const Vector R1 = response.R1().col(Index(k)), R0 = response.R0().col(Index(k));
    if (term.size == 1) {
      out.add(term.trace, R0.cast<Complex>());
      continue;
    }
    const double half = 0.5 * term.trace;
    const double discriminant = half * half - term.determinant;
    if (discriminant < 0.0) {
      const Complex mu(half, std::sqrt(-discriminant));
      const ComplexVector r =
          (mu * R1.cast<Complex>() + R0.cast<Complex>()) / (2.0 * mu - 2.0 * half);
      out.add(mu, r);
      out.add(std::conj(mu), r.conjugate());
      continue;
    }
    const double root = std::sqrt(discriminant);
    if (root <= kDoublePoleTol * (std::abs(half) + root)) return false;
    const double mu1 = half + std::copysign(root, half), mu2 = term.determinant / mu1;
    out.add(mu1, ((mu1 * R1 + R0) / (mu1 - mu2)).cast<Complex>());
    out.add(mu2, ((mu2 * R1 + R0) / (mu2 - mu1)).cast<Complex>());
  }
  out.modal = Index(out.pole.size());
  return true;
}

// C(sI − A)⁻¹B = Σ (C v_i)(w_iᵀ B)/(s − λ_i) with A = V Λ V⁻¹, wᵢᵀ the rows of V⁻¹. False when V is
// too ill-conditioned.
bool add_dense_terms(const StateSpace& dense, PoleResidues& out) {
  if (dense.nx() == 0) return true;
  const Eigen::EigenSolver<Matrix> eigen(dense.A());
  if (eigen.info() != Eigen::Success) return false;
  const ComplexMatrix V = eigen.eigenvectors();
  const Eigen::PartialPivLU<ComplexMatrix> lu(V);
  const ComplexMatrix W = lu.inverse();
  if (!W.allFinite() ||
      V.cwiseAbs().colwise().sum().maxCoeff() * W.cwiseAbs().colwise().sum().maxCoeff() >
          kMaxEigenvectorCondition)
    return false;
  const ComplexMatrix CV = dense.C() * V, WB = W * dense.B();
  for (Index i = 0; i < V.cols(); ++i) {
    const ComplexMatrix r = CV.col(i) * WB.row(i);
    out.add(eigen.eigenvalues()(i), r.reshaped());
  }
  return true;
}

double sigma_max(const ComplexVector& g, Index p, Index m) {
  if (g.size() == 0) return 0.0;
  if (p == 1 || m == 1) return g.norm();
  return Eigen::JacobiSVD<ComplexMatrix>(g.reshaped(p, m)).singularValues()(0);
}

// σ_max(G(jω)) and G, G' at many points: the modal part by ModalFrequencyResponse, the dense one
// by a Hessenberg form (not thread-safe: one object per call of the norm).
class Response {
 public:
  Response(const ModalFrequencyResponse& modal, const StateSpace& dense,
           const PoleResidues& residues)
      : modal_(modal),
        dense_(dense.A(), dense.B(), dense.C()),
        has_dense_(dense.nx() > 0),
        p_(modal.D().rows()),
        m_(modal.D().cols()),
        residues_(residues) {
    R_.resize(p_ * m_, Index(residues.pole.size()));
    for (Index i = 0; i < R_.cols(); ++i) R_.col(i) = residues.residue[std::size_t(i)];
  }

  Index p() const { return p_; }
  Index m() const { return m_; }

  // vec G(jω_k), one column per point.
  ComplexMatrix values(const Vector& w) const {
    ComplexMatrix g = modal_.evaluate(Complex(0.0, 1.0) * w.cast<Complex>());
    if (has_dense_)
      for (Index k = 0; k < w.size(); ++k) g.col(k) += dense_(Complex(0.0, w(k))).reshaped();
    return g;
  }

  // vec dG(jω)/dω = Σ_i −j r_i/(jω − λ_i)², one column per point.
  ComplexMatrix derivatives(const Vector& w) const {
    ComplexMatrix weights(R_.cols(), w.size());
    for (Index k = 0; k < w.size(); ++k)
      for (Index i = 0; i < R_.cols(); ++i) {
        const Complex u = Complex(0.0, w(k)) - residues_.pole[std::size_t(i)];
        weights(i, k) = Complex(0.0, -1.0) / (u * u);
      }
    return R_ * weights;
  }

  double gain(double w) const {
    if (std::isinf(w)) return sigma_max(modal_.D().cast<Complex>().reshaped(), p_, m_);
    return sigma_max(values(Vector::Constant(1, w)).col(0), p_, m_);
  }

 private:
  const ModalFrequencyResponse& modal_;
  HessenbergFrequencyResponse dense_;
  bool has_dense_;
  Index p_, m_;
  const PoleResidues& residues_;
  ComplexMatrix R_;
};

// The remainder bound Σ_i ‖r_i‖ h²/(|u_i|² d_i) on [c − h, c + h], dense poles paired with
// nearly cancelling modal ones.
class RemainderBound {
 public:
  explicit RemainderBound(const PoleResidues& residues) : residues_(residues) {
    const auto count = residues.pole.size();
    partner_.assign(count, -1);
    pair_norm_.assign(count, 0.0);
    for (std::size_t j = std::size_t(residues.modal); j < count; ++j) {
      Index nearest = -1;
      double distance = inf;
      for (Index i = 0; i < residues.modal; ++i)
        if (const double d = std::abs(residues.pole[std::size_t(i)] - residues.pole[j]);
            d < distance && partner_[std::size_t(i)] < 0) {
          distance = d;
          nearest = i;
        }
      if (nearest < 0 ||
          distance > kPairRadius * std::abs(residues.pole[std::size_t(nearest)].real()))
        continue;
      partner_[j] = nearest;
      partner_[std::size_t(nearest)] = Index(j);
      pair_norm_[j] = (residues.residue[j] + residues.residue[std::size_t(nearest)]).norm();
    }
  }

  double operator()(double c, double h) const {
    double sum = 0.0;
    for (std::size_t i = 0; i < residues_.pole.size(); ++i) {
      const Index other = partner_[i];
      if (other < 0) {
        sum += single(i, c, h);
      } else if (i >= std::size_t(residues_.modal)) {  // each pair once, from its dense pole
        const auto k = std::size_t(other);
        sum += std::min(single(i, c, h) + single(k, c, h), pair(k, i, c, h));
      }
    }
    return sum;
  }

 private:
  // min over ω in [c − h, c + h] of |jω − λ|.
  static double distance(Complex lambda, double c, double h) {
    const double gap = std::max({0.0, c - h - lambda.imag(), lambda.imag() - c - h});
    return std::hypot(lambda.real(), gap);
  }

  double single(std::size_t i, double c, double h) const {
    const Complex lambda = residues_.pole[i];
    const double u = std::abs(Complex(0.0, c) - lambda), d = distance(lambda, c, h);
    return residues_.norm[i] * h * h / (u * u * d);
  }

  // (r_i + r_j)/a + r_j δ/(ab), a = jω − λ_i, b = jω − λ_j: the first term's exact remainder,
  // the second's h²/2·sup|d²/dω² 1/(ab)| ≤ h²(1/(a³b) + 1/(a²b²) + 1/(ab³)).
  double pair(std::size_t i, std::size_t j, double c, double h) const {
    const Complex li = residues_.pole[i], lj = residues_.pole[j];
    const double u = std::abs(Complex(0.0, c) - li);
    const double a = distance(li, c, h), b = distance(lj, c, h);
    const double first = pair_norm_[j] * h * h / (u * u * a);
    const double second = residues_.norm[j] * std::abs(lj - li) * h * h *
                          (1.0 / (a * a * a * b) + 1.0 / (a * a * b * b) + 1.0 / (a * b * b * b));
    return first + second;
  }

  const PoleResidues& residues_;
  std::vector<Index> partner_;
  std::vector<double> pair_norm_;  // ‖r_i + r_j‖, at the dense pole j
};

struct Peak {
  double value, frequency;
};

// The gains at ω = ∞ (σ_max(D)), ω = 0 and every complex pole's single-mode peak frequency; the
// largest ones refined by golden section within ±2 half-bandwidths.
Peak candidate_peaks(const Response& response, const PoleResidues& residues) {
  std::vector<double> frequency, halfwidth;
  for (const Complex lambda : residues.pole) {
    const double re = std::abs(lambda.real()), im = lambda.imag();
    if (im <= 0.0) continue;
    frequency.push_back(im > re ? std::sqrt((im - re) * (im + re)) : im);
    halfwidth.push_back(re);
  }
  Peak best{response.gain(inf), inf};
  if (const double g0 = response.gain(0.0); g0 > best.value) best = {g0, 0.0};
  if (frequency.empty()) return best;
  const ComplexMatrix g =
      response.values(Eigen::Map<const Vector>(frequency.data(), Index(frequency.size())));
  std::vector<std::pair<double, std::size_t>> ranked;
  for (std::size_t k = 0; k < frequency.size(); ++k)
    ranked.emplace_back(sigma_max(g.col(Index(k)), response.p(), response.m()), k);
  std::sort(ranked.rbegin(), ranked.rend());
  const double threshold = kRefineFraction * std::max(best.value, ranked.front().first);
  for (std::size_t r = 0; r < ranked.size() && r < std::size_t(kMaxRefined); ++r) {
    const auto [value, k] = ranked[r];
    if (value < threshold) break;
    if (value > best.value) best = {value, frequency[k]};
    const double lo = std::max(0.0, frequency[k] - 2 * halfwidth[k]),
                 hi = frequency[k] + 2 * halfwidth[k];
    const auto refined = golden_section_maximum([&](double w) { return response.gain(w); }, lo, hi,
                                                kPeakFrequencyTol);
    if (refined.value > best.value) best = {refined.value, refined.x};
  }
  return best;
}

// An Ω with every pole's |λ| below it and the tail bound σ_max(D) + Σ ‖r_i‖/d_i on [Ω, ∞) at or
// below `target` (Ω doubled until then; +inf bound if never).
struct Tail {
  double start, bound;
};

Tail tail(const Response& response, const PoleResidues& residues, double target) {
  double omega = 1.0;
  for (const Complex lambda : residues.pole) omega = std::max(omega, 2.0 * std::abs(lambda));
  const double sigma_D = response.gain(inf);
  double bound = inf;
  for (int doubling = 0; doubling < 1000 && omega < std::numeric_limits<double>::max() / 4;
       ++doubling, omega *= 2) {
    bound = sigma_D;
    for (std::size_t i = 0; i < residues.pole.size(); ++i) {
      const Complex lambda = residues.pole[i];
      const double gap = std::max(0.0, omega - lambda.imag());
      bound += residues.norm[i] / std::hypot(lambda.real(), gap);
    }
    if (bound <= target) break;
  }
  return {omega, bound};
}

struct Interval {
  double lower, upper;
};

std::vector<Interval> initial_grid(const PoleResidues& residues, double end) {
  std::vector<double> points{0.0, end};
  for (const Complex lambda : residues.pole) {
    if (lambda.imag() < 0.0) continue;
    const double re = std::abs(lambda.real());
    for (const double offset : {-4.0, -1.0, 0.0, 1.0, 4.0})
      if (const double w = lambda.imag() + offset * re; w > 0.0 && w < end) points.push_back(w);
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  std::vector<Interval> grid;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) grid.push_back({points[k], points[k + 1]});
  return grid;
}

struct Certified {
  Peak peak;
  double upper_bound;
};

// Refines the grid breadth first until every interval's bound is within target = best·(1 + δ);
// a center above the best gain becomes the best, refined by golden section in its interval.
Certified certify(const Response& response, const PoleResidues& residues, Peak best, double delta) {
  const RemainderBound remainder(residues);
  const Tail end = tail(response, residues, best.value * (1 + delta));
  double upper = end.bound;
  std::vector<Interval> pending = initial_grid(residues, end.start);
  Index evaluated = 0;
  while (!pending.empty()) {
    if (evaluated + Index(pending.size()) > kMaxIntervals) break;
    evaluated += Index(pending.size());
    Vector center(Index(pending.size()));
    for (std::size_t k = 0; k < pending.size(); ++k)
      center(Index(k)) = 0.5 * (pending[k].lower + pending[k].upper);
    const ComplexMatrix g = response.values(center), dg = response.derivatives(center);
    std::vector<Interval> next;
    std::size_t top = pending.size();
    double top_value = best.value;
    for (std::size_t k = 0; k < pending.size(); ++k) {
      const auto K = Index(k);
      const double c = center(K), h = 0.5 * (pending[k].upper - pending[k].lower);
      const double value = sigma_max(g.col(K), response.p(), response.m());
      if (value > top_value) {
        top_value = value;
        top = k;
      }
      const double bound =
          std::max(sigma_max(g.col(K) + h * dg.col(K), response.p(), response.m()),
                   sigma_max(g.col(K) - h * dg.col(K), response.p(), response.m())) +
          remainder(c, h);
      if (bound <= best.value * (1 + delta)) continue;
      if (h <= 4 * kEpsilon * c) {  // cannot be split in floating point
        upper = std::max(upper, bound);
        continue;
      }
      next.push_back({pending[k].lower, c});
      next.push_back({c, pending[k].upper});
    }
    if (top < pending.size()) {
      best = {top_value, center(Index(top))};
      const auto refined =
          golden_section_maximum([&](double w) { return response.gain(w); }, pending[top].lower,
                                 pending[top].upper, kPeakFrequencyTol);
      if (refined.value > best.value) best = {refined.value, refined.x};
    }
    pending = std::move(next);
  }
  // Intervals left when the budget ran out: their bounds (one more evaluation) bound the norm.
  for (const Interval& interval : pending) {
    const double c = 0.5 * (interval.lower + interval.upper),
                 h = 0.5 * (interval.upper - interval.lower);
    const Vector w = Vector::Constant(1, c);
    const ComplexMatrix g = response.values(w), dg = response.derivatives(w);
    upper =
        std::max(upper, std::max(sigma_max(g.col(0) + h * dg.col(0), response.p(), response.m()),
                                 sigma_max(g.col(0) - h * dg.col(0), response.p(), response.m())) +
                            remainder(c, h));
  }
  return {best, std::max(upper, best.value * (1 + delta))};
}

// The stability test of quell::stability (default tolerance) on the blocks' poles.
constexpr double kStabilityTol = 1e-10;

}  // namespace

std::optional<HinfNorm> modal_hinf_norm(const StateSpace& sys, double tol) {
  if (sys.is_discrete() || sys.nx() == 0) return std::nullopt;
  const auto blocks = block_structure(sys.A());
  if (!blocks) return std::nullopt;
  const StateSpace modal = part(sys, blocks->modal, sys.D());
  const StateSpace dense = part(sys, blocks->dense, Matrix::Zero(sys.ny(), sys.nu()));
  PoleResidues residues;
  const ModalFrequencyResponse modal_response(modal);
  if (!add_modal_terms(modal_response, residues) || !add_dense_terms(dense, residues))
    return std::nullopt;
  const ComplexVector poles =
      Eigen::Map<const ComplexVector>(residues.pole.data(), Index(residues.pole.size()));
  const LeastStablePole worst = least_stable_pole(sys, poles);
  if (worst.pole.real() >= -kStabilityTol * std::max(1.0, std::abs(worst.pole)))
    return HinfNorm{inf, worst.frequency, inf, HinfMethod::unstable};
  if (sys.ny() == 0 || sys.nu() == 0) return HinfNorm{0.0, 0.0, 0.0, HinfMethod::modal_grid};
  const Response response(modal_response, dense, residues);
  const Peak candidate = candidate_peaks(response, residues);
  const Certified result = certify(response, residues, candidate, std::max(tol, kCertificateTol));
  return HinfNorm{result.peak.value, result.peak.frequency, result.upper_bound,
                  HinfMethod::modal_grid};
}

}  // namespace quell::detail
