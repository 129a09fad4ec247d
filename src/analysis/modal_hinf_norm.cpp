// H∞ norm of a modal model by a certified frequency search: the gain at every mode's peak
// frequency (the single-mode peak √(ω_d² − σ²) of a pole σ + jω_d), the best refined by Brent's
// method, then a grid over [0, ∞) refined until a proven upper bound of σ_max(G(jω)) between
// grid points stays within the tolerance of the best gain found — the certified-sweep idea of
// Boyd & Balakrishnan's bisection (Math. Control Signals Systems 2, 1989, §2) made cheap by the
// pole–residue form G(s) = D + Σ_i r_i/(s − λ_i) (Kailath, Linear Systems, §6.2). On a grid
// interval [a, b] of half-width h, G(jω) is its linear interpolation L(ω) between G(ja) and G(jb)
// plus an error of at most h²/2·sup‖d²G/dω²‖ (the interpolation remainder, Atkinson §3.2), and
// σ_max(L(ω)) is convex in ω, so
//   σ_max(G(jω)) ≤ max(σ_max(G(ja)), σ_max(G(jb))) + h² Σ_i ‖r_i‖/d_i³,
// d_i = min over [a, b] of |jω − λ_i| (|d²/dω² 1/(jω − λ)| = 2/|jω − λ|³). Poles farther than R
// from the interval are bounded together by h² Σ_far ‖r_i‖/R³. A pole λ_j of a dense block (the
// reduced model of an error system) that nearly cancels a modal pole λ_i (r_j ≈ −r_i) is bounded
// as a pair, (r_i + r_j)/(s − λ_i) + r_j δ/((s − λ_i)(s − λ_j)), δ = λ_j − λ_i, whose second
// derivative is small. Values are evaluated by quell::ModalFrequencyResponse (and
// quell::HessenbergFrequencyResponse for the dense blocks); the residues serve only the bound.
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
#include "quell/linalg/brent_maximum.hpp"
#include "quell/linalg/diagonal_blocks.hpp"
#include "quell/linalg/hessenberg_frequency_response.hpp"

namespace quell::detail {
namespace {

using Index = Eigen::Index;

constexpr double inf = std::numeric_limits<double>::infinity();

// Dense diagonal blocks up to this total order are evaluated by a Hessenberg form (O(r²) per
// frequency) and bounded through their eigendecomposition; larger ones take the general path.
constexpr Index kMaxDenseOrder = 64;
// The grid certifies value·(1 + max(tol, kCertificateTol)): 1e-9 stays well above the rounding of
// G at a lightly damped peak (ε/ζ ≈ 4e-12 for ζ = 5e-5), which a finer certificate could not tell
// from a real excess.
constexpr double kCertificateTol = 1e-9;
// Grid intervals evaluated at most (each costs O(n·p·m)); beyond, upper_bound is the largest
// bound of the intervals left, still proven, but looser.
constexpr Index kMaxIntervals = 200000;
// Up to this many states the general path (AB13DD, O(n³) per level) costs less than this many
// grid intervals: a search that needs more (residues that nearly cancel, as across a pole–zero
// pair of a closed loop, keep the bound above the norm however fine the grid) gives the model
// back to it. Measured: hinfsyn of an integrator spent 1.8 s in 200 000 intervals of a 3-state
// loop.
constexpr Index kSmallOrder = 64;
constexpr Index kSmallModelIntervals = 4096;
// A 2×2 block whose real poles agree to this relative distance has residues that cancel to
// working precision (a double pole): the general path takes it.
constexpr double kDoublePoleTol = 1e-8;
// Eigenvectors of a dense block with a condition number above this give residues too inaccurate
// for the bound.
constexpr double kMaxDenseEigenvectorCondition = 1e10;
// A dense pole is bounded together with the nearest modal pole when within this many of its
// half-bandwidths |Re λ|.
constexpr double kPairRadius = 10.0;
// Candidate peaks within this fraction of the largest are refined by Brent's method (the grid
// finds and refines any other that matters).
constexpr double kRefineFraction = 0.9;
constexpr Index kMaxRefined = 4;
// The rounding of σ_max(G) at a lightly damped peak, ≈ ε/ζ (4e-12 for ζ = 5e-5), with margin: a
// grid point above the best peak by less than this is that peak again.
constexpr double kPeakRounding = 1e-11;

// Diagonal blocks of A: the indices of 1×1 and 2×2 blocks and those of the larger (dense) ones.
struct BlockStructure {
  std::vector<Index> modal, dense;
};

// The states of the 1×1 and 2×2 blocks and those of the larger (dense) ones of A
// (quell::decoupled_blocks); nothing without modal blocks or with more than kMaxDenseOrder dense
// states.
std::optional<BlockStructure> block_structure(const Matrix& A) {
  BlockStructure blocks;
  Index start = 0;
  for (const Index size : decoupled_blocks(A)) {
    auto& target = size <= 2 ? blocks.modal : blocks.dense;
    for (Index k = start; k < start + size; ++k) target.push_back(k);
    start += size;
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
          kMaxDenseEigenvectorCondition)
    return false;
  const ComplexMatrix CV = dense.C() * V, WB = W * dense.B();
  for (Index i = 0; i < V.cols(); ++i) {
    const ComplexMatrix r = CV.col(i) * WB.row(i);
    out.add(eigen.eigenvalues()(i), r.reshaped());
  }
  return true;
}

// σ_max of the p×m matrix G = vec⁻¹(g): its 2-norm for a row or column; for two rows (or two
// columns) u and v, the square root of the larger eigenvalue of their 2×2 Gram matrix
// [‖u‖² b; b̄ ‖v‖²], b = u·v̄, in closed form, σ_max² = (a + c)/2 + √(((a − c)/2)² + |b|²) (a
// relative error of a few ε: σ_max is the well-conditioned end of the spectrum); otherwise the
// SVD.
double sigma_max(const ComplexVector& g, Index p, Index m) {
  if (g.size() == 0) return 0.0;
  if (p == 1 || m == 1) return g.norm();
  if (p == 2 || m == 2) {
    const Eigen::Map<const ComplexMatrix> G(g.data(), p, m);
    const auto gram = [](const auto& u, const auto& v) {
      const double a = u.squaredNorm(), c = v.squaredNorm();
      const double b = std::abs(u.dot(v));
      return std::sqrt(0.5 * (a + c) + std::hypot(0.5 * (a - c), b));
    };
    return p == 2 ? gram(G.row(0), G.row(1)) : gram(G.col(0), G.col(1));
  }
  return Eigen::JacobiSVD<ComplexMatrix>(g.reshaped(p, m)).singularValues()(0);
}

// σ_max(G(jω)) and G at many points: the modal part by ModalFrequencyResponse, the dense one
// by a Hessenberg form, and G's feedthrough D where it differs from the modal part's (not
// thread-safe: one object per call of the norm).
class Response {
 public:
  Response(const ModalFrequencyResponse& modal, const StateSpace& dense, const Matrix& D)
      : modal_(modal),
        dense_(dense.A(), dense.B(), dense.C()),
        has_dense_(dense.nx() > 0),
        D_(D),
        D_change_(D - modal.D()),
        has_D_change_(!D_change_.isZero(0.0)),
        p_(D.rows()),
        m_(D.cols()) {}

  Index p() const { return p_; }
  Index m() const { return m_; }

  // vec G(jω_k), one column per point.
  ComplexMatrix values(const Vector& w) const {
    ComplexMatrix g = modal_.evaluate(Complex(0.0, 1.0) * w.cast<Complex>());
    if (has_dense_)
      for (Index k = 0; k < w.size(); ++k) g.col(k) += dense_(Complex(0.0, w(k))).reshaped();
    if (has_D_change_) g.real().colwise() += D_change_.reshaped();
    return g;
  }

  double gain(double w) const {
    if (std::isinf(w)) return sigma_max(D_.cast<Complex>().reshaped(), p_, m_);
    return sigma_max(values(Vector::Constant(1, w)).col(0), p_, m_);
  }

 private:
  const ModalFrequencyResponse& modal_;
  HessenbergFrequencyResponse dense_;
  bool has_dense_;
  Matrix D_, D_change_;  // G's feedthrough; D_ − modal_.D()
  bool has_D_change_;
  Index p_, m_;
};

// Poles farther than max(kNearWidths·(b − a), kNearRelative·(a + b)/2) from an interval [a, b] are
// bounded together: with 1000 modes over three decades (0.7 % apart) about 15 poles are near, and
// the far ones add (number of poles)·(ζ/kNearRelative)³ ≈ 1e-6 of a resonance's own term.
constexpr double kNearWidths = 16.0;
constexpr double kNearRelative = 0.05;

// The interpolation remainder h² Σ_i ‖r_i‖/d_i³ on [a, b], dense poles paired with nearly
// cancelling modal ones.
class RemainderBound {
 public:
  explicit RemainderBound(const PoleResidues& residues) : residues_(residues) {
    const auto count = residues.pole.size();
    std::vector<Index> partner(count, -1);
    for (std::size_t j = std::size_t(residues.modal); j < count; ++j) {
      Index nearest = -1;
      double distance = inf;
      for (Index i = 0; i < residues.modal; ++i)
        if (const double d = std::abs(residues.pole[std::size_t(i)] - residues.pole[j]);
            d < distance && partner[std::size_t(i)] < 0) {
          distance = d;
          nearest = i;
        }
      if (nearest < 0 ||
          distance > kPairRadius * std::abs(residues.pole[std::size_t(nearest)].real()))
        continue;
      partner[j] = nearest;
      partner[std::size_t(nearest)] = Index(j);
      pairs_.push_back({std::size_t(nearest), j,
                        (residues.residue[j] + residues.residue[std::size_t(nearest)]).norm()});
    }
    for (std::size_t i = 0; i < count; ++i)
      if (partner[i] < 0) single_.push_back(i);
    std::sort(single_.begin(), single_.end(), [&](std::size_t x, std::size_t y) {
      return residues.pole[x].imag() < residues.pole[y].imag();
    });
    imag_.reserve(single_.size());
    norm_sum_.assign(1, 0.0);
    for (const std::size_t i : single_) {
      imag_.push_back(residues.pole[i].imag());
      norm_sum_.push_back(norm_sum_.back() + residues.norm[i]);
    }
  }

  struct Remainder {
    double all;              // h² Σ_i ‖r_i‖/d_i³
    std::size_t nearest;     // the unpaired pole with the smallest d_i (none: pole.size())
    double without_nearest;  // the same sum without it
  };

  Remainder operator()(double a, double b) const {
    const double h = 0.5 * (b - a),
                 R = std::max(kNearWidths * (b - a), kNearRelative * (a + b) / 2);
    const auto first =
        std::size_t(std::lower_bound(imag_.begin(), imag_.end(), a - R) - imag_.begin());
    const auto last =
        std::size_t(std::upper_bound(imag_.begin(), imag_.end(), b + R) - imag_.begin());
    double sum = (norm_sum_.back() - norm_sum_[last] + norm_sum_[first]) / (R * R * R);
    std::size_t nearest = residues_.pole.size();
    double nearest_term = 0.0, nearest_distance = inf;
    for (std::size_t k = first; k < last; ++k) {
      const std::size_t i = single_[k];
      const double d = distance(residues_.pole[i], a, b), term = residues_.norm[i] / (d * d * d);
      sum += term;
      if (d < nearest_distance) {
        nearest_distance = d;
        nearest = i;
        nearest_term = term;
      }
    }
    for (const Pair& pair : pairs_) {
      const Complex li = residues_.pole[pair.modal], lj = residues_.pole[pair.dense];
      const double x = distance(li, a, b), y = distance(lj, a, b);
      const double apart =
          residues_.norm[pair.modal] / (x * x * x) + residues_.norm[pair.dense] / (y * y * y);
      const double together =
          pair.sum_norm / (x * x * x) +
          residues_.norm[pair.dense] * std::abs(lj - li) *
              (1.0 / (x * x * x * y) + 1.0 / (x * x * y * y) + 1.0 / (x * y * y * y));
      sum += std::min(apart, together);
    }
    return {h * h * sum, nearest, h * h * (sum - nearest_term)};
  }

  // min over ω in [a, b] of |jω − λ|.
  static double distance(Complex lambda, double a, double b) {
    const double gap = std::max({0.0, a - lambda.imag(), lambda.imag() - b});
    return std::sqrt(lambda.real() * lambda.real() + gap * gap);
  }

 private:
  struct Pair {
    std::size_t modal, dense;
    double sum_norm;  // ‖r_i + r_j‖
  };

  const PoleResidues& residues_;
  std::vector<Pair> pairs_;
  std::vector<std::size_t> single_;  // the unpaired poles, by ascending Im λ
  std::vector<double> imag_;         // their Im λ
  std::vector<double> norm_sum_;     // prefix sums of their ‖r_i‖ (one more entry)
};

struct Peak {
  double value, frequency;
};

// The gains at ω = ∞ (σ_max(D)), ω = 0 and every complex pole's single-mode peak frequency; the
// largest ones refined by Brent's method within ±2 half-bandwidths (located there to about
// 1e-8 of a half-bandwidth: the gain at the refined point is exact to rounding).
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
    const auto refined = brent_maximum([&](double w) { return response.gain(w); }, lo, hi);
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
  double lower_gain, upper_gain;   // σ_max(G) at the ends
  ComplexVector lower_g, upper_g;  // vec G at the ends
};

// 0, end, and Im λ of every pole with Im λ ≥ 0, within (0, end). (Points at Im λ ± k·|Re λ| as
// well made the certificate dearer: 15.5M → 18.4M instructions for k ∈ {1}, 21.2M for
// k ∈ {1, 4}, on the 200-state modal model of bench/compare_octave_cli.sh.)
std::vector<double> initial_grid(const PoleResidues& residues, double end) {
  std::vector<double> points{0.0, end};
  for (const Complex lambda : residues.pole)
    if (const double w = lambda.imag(); w > 0.0 && w < end) points.push_back(w);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

struct Certified {
  Peak peak;
  double upper_bound;
};

// The two bounds of σ_max(G) on an interval (see the top of the file): the interpolation bound,
// and the same with the nearest pole's term r/(jω − λ) taken out of the interpolation and bounded
// by ‖r‖/d (tighter across a resonance well below the norm, where the interpolation remainder of
// that one term is large).
double interval_bound(const Interval& interval, const RemainderBound& remainder,
                      const PoleResidues& residues, Index p, Index m) {
  const RemainderBound::Remainder r = remainder(interval.lower, interval.upper);
  const double interpolation = std::max(interval.lower_gain, interval.upper_gain) + r.all;
  if (r.nearest >= residues.pole.size()) return interpolation;
  const Complex lambda = residues.pole[r.nearest];
  const ComplexVector& residue = residues.residue[r.nearest];
  const auto rest = [&](double w, const ComplexVector& g) {
    return sigma_max(g - residue / (Complex(0.0, w) - lambda), p, m);
  };
  const double d = RemainderBound::distance(lambda, interval.lower, interval.upper);
  const double separated =
      residues.norm[r.nearest] / d +
      std::max(rest(interval.lower, interval.lower_g), rest(interval.upper, interval.upper_g)) +
      r.without_nearest;
  return std::min(interpolation, separated);
}

// Grid intervals the search may evaluate; past them it either keeps the bound it has (proven,
// looser) or, for a model the general path handles cheaply, gives the model back.
struct Budget {
  Index intervals = kMaxIntervals;
  bool give_back = false;
};

Budget budget_for(Index states) {
  if (states <= kSmallOrder) return {.intervals = kSmallModelIntervals, .give_back = true};
  return {};
}

// Refines the grid breadth first until every interval's bound is within best·(1 + δ); a new point
// above the best gain becomes the best, refined by Brent's method within its interval. Nothing
// when the budget runs out and says to give the model back.
std::optional<Certified> certify(const Response& response, const PoleResidues& residues, Peak best,
                                 double delta, Budget budget) {
  const RemainderBound remainder(residues);
  const Tail end = tail(response, residues, best.value * (1 + delta));
  double upper = end.bound;
  const Index p = response.p(), m = response.m();
  const auto evaluate = [&](const std::vector<double>& w) {
    return response.values(Eigen::Map<const Vector>(w.data(), Index(w.size())));
  };
  const std::vector<double> points = initial_grid(residues, end.start);
  const ComplexMatrix values = evaluate(points);
  std::vector<double> gain(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    gain[k] = sigma_max(values.col(Index(k)), p, m);
    if (gain[k] > best.value) best = {gain[k], points[k]};
  }
  std::vector<Interval> pending;
  for (std::size_t k = 0; k + 1 < points.size(); ++k)
    pending.push_back({points[k], points[k + 1], gain[k], gain[k + 1], values.col(Index(k)),
                       values.col(Index(k + 1))});
  Index evaluated = Index(points.size());
  double refined_value = best.value;  // the best value after the last refinement
  while (!pending.empty()) {
    std::vector<Interval> split;
    std::vector<double> middle;
    for (Interval& interval : pending) {
      const double bound = interval_bound(interval, remainder, residues, p, m);
      if (bound <= best.value * (1 + delta)) continue;
      const double c = 0.5 * (interval.lower + interval.upper);
      const bool spent = evaluated + Index(middle.size()) >= budget.intervals;
      if (spent && budget.give_back) return std::nullopt;
      if (spent || c <= interval.lower || c >= interval.upper) {  // or cannot be split
        upper = std::max(upper, bound);
        continue;
      }
      split.push_back(std::move(interval));
      middle.push_back(c);
    }
    if (middle.empty()) break;
    evaluated += Index(middle.size());
    const ComplexMatrix g = evaluate(middle);
    pending.clear();
    std::size_t top = middle.size();
    for (std::size_t k = 0; k < middle.size(); ++k) {
      const double value = sigma_max(g.col(Index(k)), p, m);
      Interval& parent = split[k];
      pending.push_back(
          {parent.lower, middle[k], parent.lower_gain, value, parent.lower_g, g.col(Index(k))});
      pending.push_back(
          {middle[k], parent.upper, value, parent.upper_gain, g.col(Index(k)), parent.upper_g});
      if (value > best.value) {
        best = {value, middle[k]};
        top = k;
      }
    }
    // A new best within rounding of the old one is the same peak: no refinement.
    if (top == middle.size() || best.value <= refined_value * (1 + kPeakRounding)) continue;
    const auto refined = brent_maximum([&](double w) { return response.gain(w); }, split[top].lower,
                                       split[top].upper);
    if (refined.value > best.value) best = {refined.value, refined.x};
    refined_value = best.value;
  }
  return Certified{best, std::max(upper, best.value * (1 + delta))};
}

// The stability test of quell::stability (default tolerance) on the blocks' poles.
constexpr double kStabilityTol = 1e-10;

// The search on G(s) = modal(s) + C_d (sI − A_d)⁻¹ B_d with feedthrough D (the modal part's own
// D replaced): `modal` holds its 1×1 and 2×2 blocks, `dense` the dense ones (its D unused); `sys`
// is G or its modal part, for the time domain and the sizes.
std::optional<HinfNorm> modal_search(const StateSpace& sys, const ModalFrequencyResponse& modal,
                                     const StateSpace& dense, const Matrix& D, double tol) {
  PoleResidues residues;
  if (!add_modal_terms(modal, residues) || !add_dense_terms(dense, residues)) return std::nullopt;
  const ComplexVector poles =
      Eigen::Map<const ComplexVector>(residues.pole.data(), Index(residues.pole.size()));
  const LeastStablePole worst = least_stable_pole(sys, poles);
  if (worst.pole.real() >= -kStabilityTol * std::max(1.0, std::abs(worst.pole)))
    return HinfNorm{inf, worst.frequency, inf, HinfMethod::unstable};
  if (sys.ny() == 0 || sys.nu() == 0) return HinfNorm{0.0, 0.0, 0.0, HinfMethod::modal_grid};
  const Response response(modal, dense, D);
  const Peak candidate = candidate_peaks(response, residues);
  const std::optional<Certified> result =
      certify(response, residues, candidate, std::max(tol, kCertificateTol),
              budget_for(Index(residues.pole.size())));
  if (!result) return std::nullopt;
  return HinfNorm{result->peak.value, result->peak.frequency, result->upper_bound,
                  HinfMethod::modal_grid};
}

}  // namespace

std::optional<HinfNorm> modal_hinf_norm(const StateSpace& sys, double tol) {
  if (sys.is_discrete() || sys.nx() == 0) return std::nullopt;
  const auto blocks = block_structure(sys.A());
  if (!blocks) return std::nullopt;
  const bool all_modal = blocks->dense.empty();
  const StateSpace dense = part(sys, blocks->dense, Matrix::Zero(sys.ny(), sys.nu()));
  const ModalFrequencyResponse modal_response(all_modal ? sys : part(sys, blocks->modal, sys.D()));
  return modal_search(sys, modal_response, dense, sys.D(), tol);
}

std::optional<HinfNorm> modal_hinf_norm_of_difference(const StateSpace& sys,
                                                      const StateSpace& reduced, double tol) {
  if (sys.is_discrete() || reduced.is_discrete() || sys.nx() == 0 || reduced.nx() > kMaxDenseOrder)
    return std::nullopt;
  const std::optional<ModalFrequencyResponse> modal_response = ModalFrequencyResponse::of(sys);
  if (!modal_response) return std::nullopt;
  const StateSpace dense(reduced.A(), reduced.B(), -reduced.C(),
                         Matrix::Zero(reduced.ny(), reduced.nu()));
  return modal_search(sys, *modal_response, dense, sys.D() - reduced.D(), tol);
}

}  // namespace quell::detail
