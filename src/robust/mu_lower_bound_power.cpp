// The power-iteration lower bound on μ: μ_Δ(M) = max ρ_R(M Q) over Q in the structure with
// σ̄(Q) ≤ 1 (Packard & Doyle, Automatica 29, 1993, the lower bound for complex blocks; Young &
// Doyle, IEEE TAC 42, 1997, with real ones), whose local maxima satisfy the alignment conditions of
// the power iteration of Packard, Fan & Doyle (CDC 1988): with x, y the right and left eigenvectors
// of M Q for its largest eigenvalue λ and u = Mᴴ y, each block of Q maximizes Re(λ̄ uᵢᴴ Qᵢ xᵢ).
// The iteration below alternates that alignment with the eigenvectors it implies, from a
// deterministic start and seeded random ones. For real blocks an eigenvalue of M Q must be real
// (det(I − MΔ) = 0 with Δ real there): the real parameters (and the common phase of the complex
// blocks) are then swept one at a time for the crossings Im λ = 0, bisected.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "robust/mu_bounds.hpp"

namespace quell::robust_detail {
namespace {

constexpr int kPowerIterations = 200;
// The iteration has converged when |λ| changes by less than this (relative) in one step.
constexpr double kPowerTolerance = 1e-10;
// An eigenvalue of M Q counts as real when |Im λ| ≤ kRealTolerance·|λ|: the bisection of a
// crossing reaches ~1e-15 in the swept parameter, so a crossing gives |Im λ|/|λ| far below this.
constexpr double kRealTolerance = 1e-10;
constexpr int kSweepPoints = 16;  // grid of a swept parameter before bisection
constexpr int kBisections = 45;   // the bracket shrinks to 2⁻⁴⁵ ≈ 3e-14 of the grid step
// Eigenvalues of M Q below kNegligible·σ̄(M) are rounding errors of zero ones (ε·n·σ̄(M)).
constexpr double kNegligible = 1e-12;

struct Candidate {
  double floor = 0.0;  // kNegligible·σ̄(M)
  double lower = 0.0;
  ComplexMatrix Delta;
};

// σ̄(Q) of a block-diagonal Q: the largest σ̄ of its blocks.
double structured_norm(const BlockStructure& blocks, const std::vector<BlockOffset>& offsets,
                       const ComplexMatrix& Q) {
  double norm = 0.0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const auto Qi = Q.block(offsets[i].r, offsets[i].c, blocks[i].rows, blocks[i].cols);
    norm = std::max(norm, blocks[i].kind == BlockKind::full_complex
                              ? Eigen::JacobiSVD<ComplexMatrix>(Qi).singularValues()(0)
                              : std::abs(Qi(0, 0)));
  }
  return norm;
}

// Keeps Δ = Q/λ for the largest admissible eigenvalue λ of M Q (its eigenvalues given): any for
// complex structures (the phase is absorbed by the blocks), real ones only when a block is real.
void consider(const ComplexVector& eigenvalues, const ComplexMatrix& Q, double norm,
              bool real_blocks, Candidate& best) {
  if (norm == 0.0) return;
  for (Eigen::Index k = 0; k < eigenvalues.size(); ++k) {
    const Complex lambda = eigenvalues(k);
    const double magnitude = std::abs(lambda);
    if (magnitude <= best.floor || magnitude / norm <= best.lower) continue;
    if (real_blocks && std::abs(lambda.imag()) > kRealTolerance * magnitude) continue;
    best.lower = magnitude / norm;
    best.Delta = real_blocks ? ComplexMatrix(Q / lambda.real()) : ComplexMatrix(Q / lambda);
  }
}

Complex unit_phase(Complex z) { return std::abs(z) > 0.0 ? z / std::abs(z) : Complex(1.0); }

// Q's blocks aligned with x (Σc) and u (Σr) for η = λ̄: Qᵢ maximizes Re(η uᵢᴴ Qᵢ xᵢ).
void align(const BlockStructure& blocks, const std::vector<BlockOffset>& offsets,
           const ComplexVector& x, const ComplexVector& u, Complex eta, ComplexMatrix& Q) {
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const UncertaintyBlock& block = blocks[i];
    const auto xi = x.segment(offsets[i].c, block.cols);
    const auto ui = u.segment(offsets[i].r, block.rows);
    auto Qi = Q.block(offsets[i].r, offsets[i].c, block.rows, block.cols);
    const double size = ui.norm() * xi.norm();
    if (size == 0.0) continue;
    if (block.kind == BlockKind::full_complex) {
      Qi = std::conj(unit_phase(eta)) * ui * xi.adjoint() / size;
      continue;
    }
    // A repeated scalar's block is square: uᵢ and xᵢ have the same length (a full block's need
    // not, so the product is formed only here).
    const Complex s = eta * ui.dot(xi);  // η uᵢᴴ xᵢ
    if (block.kind == BlockKind::repeated_complex)
      Qi = std::conj(unit_phase(s)) * ComplexMatrix::Identity(block.rows, block.rows);
    else if (s.real() != 0.0)
      Qi = (s.real() > 0.0 ? 1.0 : -1.0) * ComplexMatrix::Identity(block.rows, block.rows);
  }
}

ComplexMatrix random_start(const BlockStructure& blocks, const std::vector<BlockOffset>& offsets,
                           std::mt19937_64& generator) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  ComplexMatrix Q = ComplexMatrix::Zero(perturbation_rows(blocks), perturbation_cols(blocks));
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const UncertaintyBlock& block = blocks[i];
    auto Qi = Q.block(offsets[i].r, offsets[i].c, block.rows, block.cols);
    if (block.kind == BlockKind::full_complex) {
      ComplexMatrix R(block.rows, block.cols);
      for (Eigen::Index k = 0; k < R.size(); ++k)
        R(k) = Complex(normal(generator), normal(generator));
      Qi = R / Eigen::JacobiSVD<ComplexMatrix>(R).singularValues()(0);
    } else {
      const Complex q = block.kind == BlockKind::repeated_real
                            ? Complex(uniform(generator))
                            : std::polar(1.0, std::numbers::pi * uniform(generator));
      Qi = q * ComplexMatrix::Identity(block.rows, block.rows);
    }
  }
  return Q;
}

// The deterministic start: Q aligned with the leading singular vectors of M.
ComplexMatrix singular_start(const ComplexMatrix& M, const BlockStructure& blocks,
                             const std::vector<BlockOffset>& offsets) {
  const Eigen::JacobiSVD<ComplexMatrix> svd(M, Eigen::ComputeThinU | Eigen::ComputeThinV);
  ComplexMatrix Q = ComplexMatrix::Zero(perturbation_rows(blocks), perturbation_cols(blocks));
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (blocks[i].kind != BlockKind::full_complex)
      Q.block(offsets[i].r, offsets[i].c, blocks[i].rows, blocks[i].cols).setIdentity();
  align(blocks, offsets, svd.matrixU().col(0), svd.matrixV().col(0), Complex(1.0), Q);
  return Q;
}

// The eigenvectors of the last alignment: x (Σc) and u = Mᴴ y (Σr).
struct Alignment {
  ComplexVector x, u;
  double rho = 0.0;  // |λ|/σ̄(Q) reached
};

Alignment power_iteration(const ComplexMatrix& M, const BlockStructure& blocks,
                          const std::vector<BlockOffset>& offsets, bool real_blocks,
                          ComplexMatrix& Q, Candidate& best) {
  Alignment last;
  double previous = -1.0;
  for (int iteration = 0; iteration < kPowerIterations; ++iteration) {
    const Eigen::ComplexEigenSolver<ComplexMatrix> eig(M * Q);
    const double norm = structured_norm(blocks, offsets, Q);
    consider(eig.eigenvalues(), Q, norm, real_blocks, best);
    Eigen::Index k = 0;
    eig.eigenvalues().cwiseAbs().maxCoeff(&k);
    const Complex lambda = eig.eigenvalues()(k);
    if (std::abs(lambda) == 0.0) return last;
    // yᴴ = row k of V⁻¹ (Vᴴ y = e_k), so that yᴴ x = 1.
    const ComplexVector y =
        eig.eigenvectors().adjoint().partialPivLu().solve(ComplexVector::Unit(M.rows(), k));
    if (!y.allFinite()) return last;
    last = {.x = eig.eigenvectors().col(k), .u = M.adjoint() * y, .rho = std::abs(lambda) / norm};
    const ComplexMatrix before = Q;
    align(blocks, offsets, last.x, last.u, std::conj(lambda), Q);
    // A fixed point (real blocks flip between ±1 and settle), or |λ| converged.
    if (Q == before || std::abs(std::abs(lambda) - previous) <= kPowerTolerance * std::abs(lambda))
      break;
    previous = std::abs(lambda);
  }
  return last;
}

// Sweeps Q(p) = set(p) over [lo, hi] for eigenvalues of M Q(p) crossing the real axis, tracked
// between grid points by nearest neighbour, and bisects each crossing.
template <class Set>
void sweep_crossings(const ComplexMatrix& M, const BlockStructure& blocks,
                     const std::vector<BlockOffset>& offsets, double lo, double hi, const Set& set,
                     Candidate& best) {
  const auto spectrum = [&](double p) {
    return Eigen::ComplexEigenSolver<ComplexMatrix>(M * set(p), false).eigenvalues().eval();
  };
  const auto nearest = [](const ComplexVector& values, Complex target) {
    Eigen::Index k = 0;
    (values.array() - target).abs().minCoeff(&k);
    return values(k);
  };
  double p0 = lo;
  ComplexVector e0 = spectrum(p0);
  for (int step = 1; step <= kSweepPoints; ++step) {
    const double p1 = lo + (hi - lo) * step / kSweepPoints;
    const ComplexVector e1 = spectrum(p1);
    for (Eigen::Index k = 0; k < e0.size(); ++k) {
      Complex left = e0(k), right = nearest(e1, left);
      if ((left.imag() > 0.0) == (right.imag() > 0.0)) continue;
      double a = p0, b = p1;
      for (int bisection = 0; bisection < kBisections; ++bisection) {
        const double mid = 0.5 * (a + b);
        const Complex value = nearest(spectrum(mid), 0.5 * (left + right));
        if ((value.imag() > 0.0) == (left.imag() > 0.0)) {
          a = mid;
          left = value;
        } else {
          b = mid;
          right = value;
        }
      }
      const ComplexMatrix Q = set(0.5 * (a + b));
      consider(spectrum(0.5 * (a + b)), Q, structured_norm(blocks, offsets, Q), true, best);
    }
    p0 = p1;
    e0 = e1;
  }
}

void sweep_real_parameters(const ComplexMatrix& M, const BlockStructure& blocks,
                           const std::vector<BlockOffset>& offsets, const ComplexMatrix& Q,
                           Candidate& best) {
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (blocks[i].kind != BlockKind::repeated_real) continue;
    const auto set = [&](double q) {
      ComplexMatrix Qp = Q;
      Qp.block(offsets[i].r, offsets[i].c, blocks[i].rows, blocks[i].cols) =
          q * ComplexMatrix::Identity(blocks[i].rows, blocks[i].rows);
      return Qp;
    };
    sweep_crossings(M, blocks, offsets, -1.0, 1.0, set, best);
  }
  const bool complex_blocks = std::any_of(blocks.begin(), blocks.end(), [](const auto& block) {
    return block.kind != BlockKind::repeated_real;
  });
  if (!complex_blocks) return;
  const auto rotate = [&](double phase) {
    ComplexMatrix Qp = Q;
    for (std::size_t i = 0; i < blocks.size(); ++i)
      if (blocks[i].kind != BlockKind::repeated_real)
        Qp.block(offsets[i].r, offsets[i].c, blocks[i].rows, blocks[i].cols) *=
            std::polar(1.0, phase);
    return Qp;
  };
  sweep_crossings(M, blocks, offsets, 0.0, 2.0 * std::numbers::pi, rotate, best);
}

// The vertices q_i = sign Re(e^{jθ} sᵢ), sᵢ = uᵢᴴ xᵢ, θ ∈ [0, π), of the real blocks: the
// alignment for every phase of λ (for a rank-one M they hold the vertex next to the optimum,
// Young 1994), each swept for crossings.
void sweep_phase_vertices(const ComplexMatrix& M, const BlockStructure& blocks,
                          const std::vector<BlockOffset>& offsets, const ComplexMatrix& Q,
                          const Alignment& alignment, Candidate& best) {
  if (alignment.x.size() == 0) return;
  std::vector<double> breaks;
  std::vector<Complex> s(blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (blocks[i].kind != BlockKind::repeated_real) continue;
    s[i] = alignment.u.segment(offsets[i].r, blocks[i].rows)
               .dot(alignment.x.segment(offsets[i].c, blocks[i].cols));
    if (std::abs(s[i]) == 0.0) continue;
    breaks.push_back(std::fmod(0.5 * std::numbers::pi - std::arg(s[i]) + 2.0 * std::numbers::pi,
                               std::numbers::pi));
  }
  std::sort(breaks.begin(), breaks.end());
  for (std::size_t k = 0; k < breaks.size(); ++k) {
    const double next = k + 1 < breaks.size() ? breaks[k + 1] : breaks[0] + std::numbers::pi;
    const Complex rotation = std::polar(1.0, 0.5 * (breaks[k] + next));
    ComplexMatrix vertex = Q;
    for (std::size_t i = 0; i < blocks.size(); ++i)
      if (blocks[i].kind == BlockKind::repeated_real && std::abs(s[i]) > 0.0)
        vertex.block(offsets[i].r, offsets[i].c, blocks[i].rows, blocks[i].cols) =
            ((rotation * s[i]).real() > 0.0 ? 1.0 : -1.0) *
            ComplexMatrix::Identity(blocks[i].rows, blocks[i].rows);
    sweep_real_parameters(M, blocks, offsets, vertex, best);
  }
}

}  // namespace

void mu_lower_bound_power(const ComplexMatrix& M, const BlockStructure& blocks,
                          const MussvOptions& options, double upper, MussvResult& result) {
  const std::vector<BlockOffset> offsets = block_offsets(blocks);
  const bool real_blocks = has_real_blocks(blocks);
  std::mt19937_64 generator(options.seed);
  Candidate best{.floor = kNegligible * Eigen::JacobiSVD<ComplexMatrix>(M).singularValues()(0)};
  const auto met = [&] { return best.lower >= upper * (1.0 - kBoundsMet); };
  ComplexMatrix best_Q;
  Alignment best_alignment;
  for (int start = 0; start <= options.restarts && !met(); ++start) {
    ComplexMatrix Q =
        start == 0 ? singular_start(M, blocks, offsets) : random_start(blocks, offsets, generator);
    const Alignment alignment = power_iteration(M, blocks, offsets, real_blocks, Q, best);
    if (start == 0 || alignment.rho > best_alignment.rho) {
      best_Q = Q;
      best_alignment = alignment;
    }
  }
  // The real sweeps from the start that reached the largest spectral radius.
  if (real_blocks && !met()) {
    sweep_real_parameters(M, blocks, offsets, best_Q, best);
    if (!met()) sweep_phase_vertices(M, blocks, offsets, best_Q, best_alignment, best);
  }
  result.lower = best.lower;
  result.Delta = best.lower > 0.0
                     ? best.Delta
                     : ComplexMatrix::Zero(perturbation_rows(blocks), perturbation_cols(blocks));
}

}  // namespace quell::robust_detail
