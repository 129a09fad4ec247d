// μ certified over frequency intervals (Ferreres & Biannic, Int. J. Control 74, 2001; Roos &
// Biannic, ACC 2010): M in modal form, per interval the near modes as real scalars of the
// frequency and the rest as one full complex block of norm ε (see mu_interval_bound.hpp), and the
// cover of [0, ∞) by intervals that grow where they certify and shrink where they do not.
#include "quell/robust/mu_interval_bound.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <vector>

#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/balance.hpp"
#include "quell/robust/mussv.hpp"
#include "robust/mu_bounds.hpp"
#include "robust/worst_case_gain.hpp"

namespace quell {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The width below which an interval is not split whatever its ratio: relative to ω₀ and to the
// smallest pole magnitude (rounding of jω₀ − λ).
constexpr double kWidthFloor = 1e-12;
// The first interval's half-width, relative to the first end of the cover.
constexpr double kFirstWidth = 1e-3;
// The bracket of an interval's own β doubles at most this often (a factor 2^60 ≈ 1e18).
constexpr int kMaxDoublings = 60;
// A mode is a candidate for the exact treatment when the interval's half-width is at least this
// share of its distance to the mode (its resolvent varies by more than ~10 % over the interval).
constexpr double kNearReach = 0.1;
// The tail ω ≥ Ω starts at Ω = kTailStart·max|λ| and grows by kTailGrowth while it fails.
constexpr double kTailStart = 2.0;
constexpr double kTailGrowth = 4.0;
constexpr int kMaxTailSteps = 40;
// The raise of the first pass: at least twice the bound (a bound far below μ's supremum, as a
// grid's peak under a real parameter's spike, would otherwise creep up by the tolerance).
constexpr double kFirstPassGrowth = 2.0;

const Complex kJ(0.0, 1.0);
// The D/G minimization of an interval's test stops once its bound is below this (it certifies).
constexpr double kCertifyTarget = 0.999;

// M(s) = D + Ĉ (sI − Λ − Γ)⁻¹ B̂ exactly, Λ = diag(lambda), each mode balanced (‖cₖ‖ = ‖bₖ‖);
// gamma = ‖Γ‖_F, the error of the computed eigenvectors.
struct ModalForm {
  ComplexVector lambda;
  ComplexMatrix C, B, D;
  Vector weight;  // ‖cₖ‖‖bₖ‖
  double gamma = 0.0;
};

// The eigenvectors of the balanced A (D⁻¹AD, D of powers of two: the same M exactly), whose
// condition and residual are far smaller than the unbalanced A's (lightly damped blocks have
// norm ω² but eigenvalues ω).
ModalForm modal_form(const StateSpace& M) {
  const Vector d = balancing_scales(M.A());
  const ComplexMatrix A = (d.cwiseInverse().asDiagonal() * M.A() * d.asDiagonal()).cast<Complex>();
  const Eigen::ComplexEigenSolver<ComplexMatrix> eig(A);
  require<NumericalError>(eig.info() == Eigen::Success,
                          "mu_interval_bound: the eigenvalues of A did not converge");
  const ComplexMatrix& V = eig.eigenvectors();
  const Eigen::PartialPivLU<ComplexMatrix> lu(V);
  ModalForm f{.lambda = eig.eigenvalues(),
              .C = (M.C() * d.asDiagonal()).cast<Complex>() * V,
              .B = lu.solve((d.cwiseInverse().asDiagonal() * M.B()).cast<Complex>()),
              .D = M.D().cast<Complex>()};
  ComplexMatrix Gamma = lu.solve(A * V - V * f.lambda.asDiagonal());
  const Eigen::Index n = A.rows();
  f.weight.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double c = f.C.col(k).norm(), b = f.B.row(k).norm();
    f.weight(k) = c * b;
    if (c == 0.0 || b == 0.0) continue;
    const double s = std::sqrt(b / c);  // V's column k times s: Γ → S⁻¹ Γ S
    f.C.col(k) *= s;
    f.B.row(k) /= s;
    Gamma.row(k) /= s;
    Gamma.col(k) *= s;
  }
  f.gamma = Gamma.norm();
  require<NumericalError>(std::isfinite(f.gamma),
                          "mu_interval_bound: the eigenvectors of A are singular (a defective A)");
  return f;
}

// The distance from λ to the segment j·[lo, hi] (hi may be inf).
double segment_distance(Complex lambda, double lo, double hi) {
  return std::abs(Complex(lambda.real(), lambda.imag() - std::clamp(lambda.imag(), lo, hi)));
}

// ‖diag(√w) X‖₂ for X n×k, k small: √λ_max(Xᴴ diag(w) X).
double weighted_norm(const ComplexMatrix& X, const Vector& w) {
  const ComplexMatrix G = X.adjoint() * w.asDiagonal() * X;
  if (G.size() == 0) return 0.0;
  const Eigen::SelfAdjointEigenSolver<ComplexMatrix> eig(G, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
}

// The error of the modal form over a set where |Rₖₖ| ≤ inverse_distance(k): ‖ĈR‖ γ ‖RB̂‖ /
// (1 − γ‖R‖), Frobenius norms for the first two (inf when γ‖R‖ ≥ 1).
double modal_error(const ModalForm& f, const Vector& inverse_distance) {
  if (f.gamma == 0.0) return 0.0;
  const double reach = f.gamma * inverse_distance.maxCoeff();
  if (!(reach < 1.0)) return kInf;
  return (f.C * inverse_distance.asDiagonal()).norm() * f.gamma *
         (inverse_distance.asDiagonal() * f.B).norm() / (1.0 - reach);
}

// The ball's ε for the modes weighted by e (0 for the modes left out), plus the modal error.
double ball_radius(const ModalForm& f, const Vector& e, const Vector& inverse_distance) {
  return weighted_norm(f.C.transpose(), e) * weighted_norm(f.B, e) +
         modal_error(f, inverse_distance);
}

// The μ problem of one interval (or of the tail): N, its structure, ε.
struct IntervalProblem {
  ComplexMatrix N;
  BlockStructure structure;
  double epsilon = 0.0;
  int shape = 0;  // 2·(near modes) + (1 if the ball is there): the structure's kind
};

// N = [diag(a) 0 B_n; 0 0 √ε I; C_n √ε I M₀] (mu_interval_bound.hpp) for the modes `near`
// (a, B_n's rows and C_n's columns given per mode), the E block left out when ε = 0.
IntervalProblem assemble(const ComplexVector& a, const ComplexMatrix& Bn, const ComplexMatrix& Cn,
                         double epsilon, const ComplexMatrix& M0, const BlockStructure& blocks) {
  const Eigen::Index q = a.size(), p = M0.rows(), m = M0.cols();
  const bool ball = epsilon > 0.0;
  const Eigen::Index er = ball ? m : 0, ec = ball ? p : 0;
  IntervalProblem P{.N = ComplexMatrix::Zero(q + er + p, q + ec + m),
                    .epsilon = epsilon,
                    .shape = static_cast<int>(2 * q) + (ball ? 1 : 0)};
  P.N.topLeftCorner(q, q) = a.asDiagonal();
  P.N.block(0, q + ec, q, m) = Bn;
  P.N.block(q + er, 0, p, q) = Cn;
  P.N.bottomRightCorner(p, m) = M0;
  P.structure.assign(static_cast<std::size_t>(q),
                     {.kind = BlockKind::repeated_real, .rows = 1, .cols = 1});
  if (ball) {
    const double s = std::sqrt(epsilon);
    P.N.block(q, q + ec, m, m).diagonal().setConstant(s);
    P.N.block(q + er, q, p, p).diagonal().setConstant(s);
    P.structure.push_back({.kind = BlockKind::full_complex,
                           .rows = static_cast<int>(p),
                           .cols = static_cast<int>(m)});
  }
  P.structure.insert(P.structure.end(), blocks.begin(), blocks.end());
  return P;
}

// The problem of [ω₀ − r, ω₀ + r]: the (at most `near_modes`) modes of largest eₖ‖cₖ‖‖bₖ‖ whose
// distance is within r/kNearReach exactly, the rest in the ball.
IntervalProblem interval_problem(const ModalForm& f, const BlockStructure& blocks, double w0,
                                 double r, int near_modes) {
  const Eigen::Index n = f.lambda.size();
  ComplexVector rho(n);
  Vector e(n), inverse_distance(n), score(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    rho(k) = 1.0 / (kJ * w0 - f.lambda(k));
    inverse_distance(k) = 1.0 / segment_distance(f.lambda(k), w0 - r, w0 + r);
    e(k) = r * std::abs(rho(k)) * inverse_distance(k);
    score(k) = r * inverse_distance(k) >= kNearReach ? e(k) * f.weight(k) : 0.0;
  }
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index(0));
  const auto q = static_cast<Eigen::Index>(
      std::min<std::size_t>(static_cast<std::size_t>(near_modes), order.size()));
  std::partial_sort(order.begin(), order.begin() + q, order.end(),
                    [&](Eigen::Index i, Eigen::Index j) { return score(i) > score(j); });
  Eigen::Index exact = 0;
  while (exact < q && score(order[static_cast<std::size_t>(exact)]) > 0.0) ++exact;
  const Eigen::Index p = f.D.rows(), m = f.D.cols();
  ComplexVector a(exact);
  ComplexMatrix Bn(exact, m), Cn(p, exact);
  for (Eigen::Index i = 0; i < exact; ++i) {
    const Eigen::Index k = order[static_cast<std::size_t>(i)];
    a(i) = -kJ * r * rho(k);
    Bn.row(i) = rho(k) * f.B.row(k);
    Cn.col(i) = a(i) * f.C.col(k);
    e(k) = 0.0;
  }
  const ComplexMatrix M0 = f.D + f.C * rho.asDiagonal() * f.B;  // M(jω₀), every mode
  return assemble(a, Bn, Cn, ball_radius(f, e, inverse_distance), M0, blocks);
}

// The tail ω ≥ Ω: M(jω) = D + E, |1/(jω − λₖ)| ≤ 1/distₖ over the ray.
IntervalProblem tail_problem(const ModalForm& f, const BlockStructure& blocks, double omega) {
  const Eigen::Index n = f.lambda.size();
  Vector inverse_distance(n);
  for (Eigen::Index k = 0; k < n; ++k)
    inverse_distance(k) = 1.0 / segment_distance(f.lambda(k), omega, kInf);
  return assemble(ComplexVector(0), ComplexMatrix(0, f.D.cols()), ComplexMatrix(f.D.rows(), 0),
                  ball_radius(f, inverse_distance, inverse_distance), f.D, blocks);
}

// One pass of the cover at the certificate's bound (raising it as needed).
class Cover {
 public:
  // A raise sets the bound to at least `growth` times the bound before it.
  Cover(const ModalForm& f, const BlockStructure& blocks, const MuIntervalOptions& options,
        double growth, MuIntervalCertificate& certificate)
      : f_(f), blocks_(blocks), options_(options), growth_(growth), out_(certificate) {}

  // Covers [from, to] left to right; the frequency reached (to if complete).
  double cover(double from, double to) {
    double a = from;
    if (h_ == 0.0) h_ = kFirstWidth * to;
    while (a < to) {
      if (exhausted()) return a;
      h_ = std::min(h_, 0.5 * (to - a));
      const double c = a + h_;
      const IntervalProblem P = interval_problem(f_, blocks_, c, h_, options_.near_modes);
      if (certifies(P, out_.bound) || tight(c, h_)) {
        if (!certifies_last_ && !raise(P, c - h_, c + h_)) return a;
        a = c + h_ >= to * (1.0 - kWidthFloor) ? to : c + h_;
        ++out_.intervals;
        h_ *= 2.0;
      } else {
        h_ *= 0.5;
      }
    }
    return to;
  }

  // Certifies ω ≥ omega at the bound, raising it where the tail's ball is already within the
  // tight ratio of M's size there; false if it does not (a larger omega may).
  bool tail(double omega) {
    if (exhausted()) return false;
    const IntervalProblem P = tail_problem(f_, blocks_, omega);
    if (!certifies(P, out_.bound)) {
      const double size = Eigen::JacobiSVD<ComplexMatrix>(f_.D).singularValues()(0);
      if (P.epsilon > options_.tight_ratio * std::max(size, out_.bound)) return false;
      if (!raise(P, omega, kInf)) return false;
    }
    ++out_.intervals;
    return true;
  }

  bool exhausted() const { return out_.evaluations >= options_.max_evaluations; }

  // The interval of the largest own β (0: none computed), in ω.
  double largest_own = 0.0, worst_from = 0.0, worst_to = 0.0;

 private:
  bool tight(double c, double h) const {
    double nearest = kInf, smallest = kInf;
    for (const Complex lambda : f_.lambda) {
      nearest = std::min(nearest, segment_distance(lambda, c - h, c + h));
      smallest = std::min(smallest, std::abs(lambda));
    }
    return h <= kWidthFloor * std::max(c, smallest) || h <= options_.tight_ratio * nearest;
  }

  // μ(diag(I, I/β)·N) < 1: μ_Δ(M(jω)) < β over the interval. The scalings that certified the
  // last problem of the same structure are tried first (one Hermitian eigenvalue problem,
  // mu_scaled_bound), the D/G minimization only where they do not certify, stopped once it is
  // below kCertifyTarget (AB13MD took up to 2.4 s on some 4×4 mixed problems near 1).
  bool certifies(const IntervalProblem& P, double beta) {
    certifies_last_ = beta > 0.0 && below_one(P, beta);
    return certifies_last_;
  }

  bool below_one(const IntervalProblem& P, double beta) {
    if (!std::isfinite(P.epsilon)) return false;  // the modal form's error covers a pole
    ++out_.evaluations;
    const ComplexMatrix N = robust_detail::skewed(P.N, f_.D.rows(), beta);
    MussvResult& warm = warm_[P.shape];
    if (!warm.D.empty() && mu_scaled_bound(N, P.structure, warm.D, warm.G) < 1.0) return true;
    MussvResult bound;
    robust_detail::mu_upper_bound_dg(N, P.structure, kCertifyTarget, bound);
    if (bound.upper >= 1.0) return false;
    warm = std::move(bound);
    return true;
  }

  // The problem's own least β (bracketed to the tolerance, its upper end certified) becomes the
  // bound, with the tolerance as slack for the intervals that follow. False if no β up to
  // 2^kMaxDoublings times the start certifies it or the evaluations run out first.
  bool raise(const IntervalProblem& P, double from, double to) {
    if (!std::isfinite(P.epsilon)) return false;
    const Eigen::Index p = f_.D.rows(), m = f_.D.cols();
    // The rows into Δ are zero: μ_Δ(M(jω)) = 0 on the interval.
    const double scale = Eigen::JacobiSVD<ComplexMatrix>(P.N.bottomRows(p)).singularValues()(0);
    if (scale == 0.0) return true;
    const auto test = [&](double beta) { return below_one(P, beta); };
    const double point = robust_detail::mu_upper_bound(P.N.bottomRightCorner(p, m), blocks_);
    double lo = out_.bound;
    double hi =
        std::max({2.0 * lo, point * (1.0 + 2.0 * options_.tolerance), options_.tolerance * scale});
    for (int k = 0; !test(hi); ++k) {
      if (k == kMaxDoublings || exhausted()) return false;
      lo = hi;
      hi *= 2.0;
    }
    while (hi - lo > options_.tolerance * hi && !exhausted()) {
      const double mid = lo > 0.0 ? std::sqrt(lo * hi) : 0.5 * hi;
      (test(mid) ? hi : lo) = mid;
    }
    out_.bound = std::max(hi * (1.0 + options_.tolerance), growth_ * out_.bound);
    if (hi > largest_own) {
      largest_own = hi;
      worst_from = from;
      worst_to = to;
    }
    return true;
  }

  const ModalForm& f_;
  const BlockStructure& blocks_;
  const MuIntervalOptions& options_;
  double growth_;
  MuIntervalCertificate& out_;
  double h_ = 0.0;  // the next interval's half-width
  bool certifies_last_ = false;
  // The scalings of the last bound below 1 per IntervalProblem::shape (empty: none yet).
  std::map<int, MussvResult> warm_;
};

void check_options(const MuIntervalOptions& o) {
  require(std::isfinite(o.start) && o.start >= 0.0,
          "mu_interval_bound: start is {} (expected finite, >= 0)", o.start);
  require(o.tolerance > 0.0 && o.tolerance < 1.0,
          "mu_interval_bound: tolerance is {} (expected in (0, 1))", o.tolerance);
  require(o.tight_ratio > 0.0 && o.tight_ratio < 1.0,
          "mu_interval_bound: tight_ratio is {} (expected in (0, 1))", o.tight_ratio);
  require(o.near_modes >= 0, "mu_interval_bound: near_modes is {} (expected >= 0)", o.near_modes);
  require(o.max_evaluations > 0, "mu_interval_bound: max_evaluations is {} (expected > 0)",
          o.max_evaluations);
}

// One cover of [0, ∞) from `start`; the largest own β of a problem and where.
struct Pass {
  MuIntervalCertificate certificate;
  double largest_own = 0.0;
};

Pass cover_axis(const ModalForm& f, const BlockStructure& blocks, const MuIntervalOptions& options,
                double start, double growth) {
  Pass pass{.certificate = {.bound = start}};
  MuIntervalCertificate& out = pass.certificate;
  Cover cover(f, blocks, options, growth, out);
  double omega = kTailStart * f.lambda.cwiseAbs().maxCoeff(), from = 0.0;
  for (int step = 0; step < kMaxTailSteps; ++step) {
    const double reached = cover.cover(from, omega);
    if (reached < omega) {
      out.certified_to = reached;
      break;
    }
    out.certified_to = omega;
    if (cover.tail(omega)) {
      out.certified_to = kInf;
      break;
    }
    if (cover.exhausted()) break;
    from = omega;
    omega *= kTailGrowth;
  }
  pass.largest_own = cover.largest_own;
  out.worst_from = cover.worst_from;
  out.worst_to = cover.worst_to;
  return pass;
}

}  // namespace

bool MuIntervalCertificate::complete() const { return std::isinf(certified_to); }

double frequency_interval_radius(const StateSpace& M, double w0, double r) {
  require(std::isfinite(w0) && w0 >= 0.0 && std::isfinite(r) && r >= 0.0,
          "frequency_interval_radius: w0 = {} and r = {} (expected finite, >= 0)", w0, r);
  require(!M.is_discrete(), "frequency_interval_radius: M is discrete (expected continuous time)");
  if (M.nx() == 0) return 0.0;
  const ModalForm f = modal_form(M);
  const Eigen::Index n = f.lambda.size();
  Vector e(n), inverse_distance(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    inverse_distance(k) = 1.0 / segment_distance(f.lambda(k), w0 - r, w0 + r);
    e(k) = r * inverse_distance(k) / std::abs(kJ * w0 - f.lambda(k));
  }
  return ball_radius(f, e, inverse_distance);
}

MuIntervalCertificate mu_interval_bound(const StateSpace& M, const BlockStructure& blocks,
                                        const MuIntervalOptions& options) {
  check_block_structure(blocks, M.ny(), M.nu(), "mu_interval_bound: M");
  check_options(options);
  require(!M.is_discrete(), "mu_interval_bound: M is discrete (expected continuous time)");
  require(stability(M) == Stability::stable, "mu_interval_bound: M is {} (expected stable)",
          to_string(stability(M)));
  if (M.nx() == 0) {  // a constant M: μ of D at every frequency
    return {.bound = std::max(options.start,
                              robust_detail::mu_upper_bound(M.D().cast<Complex>(), blocks)),
            .certified_to = kInf,
            .evaluations = 1};
  }
  const ModalForm f = modal_form(M);
  // First pass: raises of at least 2×, so few; second, from the largest own β of an interval
  // (a lower estimate of what the cover needs), raises of the tolerance only. The second's
  // certificate where it completes lower, the first's otherwise: both are certificates.
  const Pass first = cover_axis(f, blocks, options, options.start, kFirstPassGrowth);
  if (!first.certificate.complete() || first.largest_own == 0.0) return first.certificate;
  const double restart = std::max(options.start, first.largest_own * (1.0 + options.tolerance));
  MuIntervalOptions rest = options;
  rest.max_evaluations = options.max_evaluations - first.certificate.evaluations;
  if (rest.max_evaluations <= 0) return first.certificate;
  Pass second = cover_axis(f, blocks, rest, restart, 1.0);
  const bool better =
      second.certificate.complete() && second.certificate.bound < first.certificate.bound;
  MuIntervalCertificate out = better ? second.certificate : first.certificate;
  if (better && second.largest_own == 0.0) {  // no raise: the worst interval is the first's
    out.worst_from = first.certificate.worst_from;
    out.worst_to = first.certificate.worst_to;
  }
  out.evaluations = first.certificate.evaluations + second.certificate.evaluations;
  out.intervals = first.certificate.intervals + second.certificate.intervals;
  return out;
}

}  // namespace quell
