// Linear simulation (MATLAB lsim): a continuous model is sampled once for the input's step with
// a zero- or first-order hold (Franklin, Powell & Workman, "Digital Control of Dynamic Systems",
// 3rd ed., §6.3), then the recurrence x[k+1] = Φ x[k] + Γ0 u[k] + Γ1 u[k+1], y[k] = C x[k] + D u[k]
// is propagated in blocks of samples: the outputs C·X + D·U of a block are one matrix product,
// and so are the input terms Γ·U of a model with many inputs (with few, each step forms its own),
// so only Φ·x (+ Γ u) remains per sample. Φ is split into the independent
// diagonal blocks it has after a permutation (a modal model's 2×2 blocks stay 2×2 under e^{ATs}),
// which makes a step O(Σ bᵢ²) instead of O(n²) without any change of basis. Independent groups of
// states evolve apart: on long records they are dealt to a few threads, each simulating its groups
// and their share C_g·x_g of the output.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>

#include "quell/base/error.hpp"
#include "quell/base/run_tasks.hpp"
#include "quell/linalg/coupled_groups.hpp"
#include "quell/lti/sampled_hold.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// Relative tolerance on the spacing of the time grid (the header's contract).
constexpr double kGridRtol = 1e-6;
// Samples per block: the block's states (n × kBlock doubles) stay in cache while C·X is formed.
constexpr Index kBlock = 1024;
// Automatic threads: one per kStatesPerThread states, on records of at least kParallelSamples
// samples (a thread costs ~0.1 ms to start; 2^16 samples of 16 states take ~10 ms).
constexpr Index kStatesPerThread = 16;
constexpr Index kParallelSamples = Index{1} << 16;
// Models with up to this many inputs get Γ0 u[k] + Γ1 u[k+1] inside each step (one product of
// [Γ0 Γ1], n × 2m, with the adjacent columns u[k], u[k+1]); with more, one matrix product per block
// of samples forms them. With few inputs that product's inner dimension is m, and Eigen's kernel
// then spends its time zeroing, packing and re-reading the n × kBlock result: a 60-state,
// 3-input first-order-hold lsim of 2·10⁵ samples took 641M instructions, 492M this way. Even one
// product [Γ0 Γ1]·[u[k]; u[k+1]] per block, written straight into the block's state columns (no
// second pass), has inner dimension 2m = 6 there: quell sim of 10⁶ such samples took 5.24G
// instructions against 4.90G in the steps, at the same CPU time (366 ms); adding [Γ0 Γ1]'s
// columns scaled by u in each step instead of this product took 5.29G.
constexpr Index kStepInputs = 8;

void require_input(const StateSpace& sys, const Matrix& u, const Vector& t, const Vector& x0) {
  require(t.size() >= 1, "lsim: the time grid t is empty, expected at least one sample");
  require(u.rows() == t.size(), "lsim: u has {} rows, expected one per time sample ({})", u.rows(),
          t.size());
  require(u.cols() == sys.nu(), "lsim: u must have {} columns (one per model input), got {}",
          sys.nu(), u.cols());
  require(x0.size() == 0 || x0.size() == sys.nx(),
          "lsim: x0 must have {} entries (one per state) or none, got {}", sys.nx(), x0.size());
  require(u.allFinite() && x0.allFinite(), "lsim: u and x0 must be finite");
  require(t.allFinite(), "lsim: the time grid t must be finite");
}

using Groups = std::vector<std::vector<Index>>;

int thread_count(const LsimOptions& options, Index samples, Index states, std::size_t groups) {
  require(options.threads >= 0, "lsim: options.threads: expected >= 0, got {}", options.threads);
  const auto limit = static_cast<Index>(std::clamp<std::size_t>(groups, 1, kBlock));
  if (options.threads > 0) return static_cast<int>(std::min<Index>(options.threads, limit));
  if (samples < kParallelSamples) return 1;
  const Index cores = std::max<Index>(1, std::thread::hardware_concurrency());
  return static_cast<int>(std::max<Index>(1, std::min({cores, states / kStatesPerThread, limit})));
}

// The groups dealt to `parts` parts in turn: coupled_groups orders them by size, so each part
// gets a like share of each size and keeps that order.
std::vector<Groups> deal(const Groups& groups, int parts) {
  std::vector<Groups> dealt(static_cast<std::size_t>(parts));
  for (std::size_t g = 0; g < groups.size(); ++g) dealt[g % dealt.size()].push_back(groups[g]);
  return dealt;
}

// The grid's step; for a discrete model it must equal Ts, for a continuous one it must be uniform.
double grid_step(const StateSpace& sys, const Vector& t) {
  const Index N = t.size();
  if (N < 2) return sys.is_discrete() ? sys.Ts() : 0.0;
  const double h = sys.is_discrete() ? sys.Ts() : (t(N - 1) - t(0)) / static_cast<double>(N - 1);
  for (Index k = 1; k < N; ++k) {
    const double dt = t(k) - t(k - 1);
    require(std::abs(dt - h) <= kGridRtol * h,
            "lsim: t must be uniform with step {} (to {} relative{}), but t({}) − t({}) = {}", h,
            kGridRtol, sys.is_discrete() ? ", the model's Ts" : "", k, k - 1, dt);
  }
  return h;
}

// Φ after the permutation that makes it block diagonal, stored for a fast step. The permuted
// state vector is [singles; first states of the 2×2 blocks; their second states; larger blocks],
// so the 1×1 and 2×2 blocks (all of a modal model's) are stepped by loops the compiler vectorizes.
struct BlockDiagonal {
  std::vector<Index> order;    // permuted state i is original state order[i]
  Vector singles;              // the 1×1 blocks
  Vector p11, p21, p12, p22;   // entry (r, c) of each 2×2 block
  std::vector<Matrix> larger;  // the other blocks, in order
};

// Φ's blocks on `groups` (independent groups of Φ's states, ordered by size).
BlockDiagonal block_diagonal(const Matrix& Phi, const Groups& groups) {
  BlockDiagonal blocks;
  const auto count = [&](std::size_t size) {
    return std::count_if(groups.begin(), groups.end(),
                         [&](const auto& g) { return g.size() == size; });
  };
  const Index S = count(1), P = count(2);
  blocks.singles.resize(S);
  for (Index k = 0; k < S; ++k) {
    blocks.singles(k) = Phi(groups[k][0], groups[k][0]);
    blocks.order.push_back(groups[k][0]);
  }
  for (auto* entry : {&blocks.p11, &blocks.p21, &blocks.p12, &blocks.p22}) entry->resize(P);
  for (Index k = 0; k < P; ++k) {
    const auto& g = groups[S + k];
    blocks.p11(k) = Phi(g[0], g[0]);
    blocks.p21(k) = Phi(g[1], g[0]);
    blocks.p12(k) = Phi(g[0], g[1]);
    blocks.p22(k) = Phi(g[1], g[1]);
  }
  for (const Index r : {0, 1})
    for (Index k = 0; k < P; ++k) blocks.order.push_back(groups[S + k][r]);
  for (auto g = groups.begin() + S + P; g != groups.end(); ++g) {
    blocks.larger.push_back(Phi(*g, *g));
    blocks.order.insert(blocks.order.end(), g->begin(), g->end());
  }
  return blocks;
}

// The recurrence of a set of Φ's independent groups in permuted coordinates, with workspaces
// sized once: the loop does not allocate. Its output is those states' share C_g·x_g (+ D·u when
// `feedthrough`).
class Propagator {
 public:
  Propagator(const SampledHold& hold, const StateSpace& sys, const Groups& groups, bool feedthrough)
      : blocks_(block_diagonal(hold.Phi, groups)),
        C_(sys.C()(Eigen::all, blocks_.order)),
        D_(feedthrough ? sys.D() : Matrix()),
        Gamma0_(hold.Gamma0(blocks_.order, Eigen::all)),
        Gamma1_(hold.Gamma1.size() ? Matrix(hold.Gamma1(blocks_.order, Eigen::all)) : Matrix()),
        inputs_in_step_(Gamma0_.cols() <= kStepInputs),
        Gamma01_(inputs_in_step_ ? stacked(Gamma0_, Gamma1_) : Matrix()),
        X_(C_.cols(), kBlock),
        W_(inputs_in_step_ ? 0 : C_.cols(), kBlock),
        U_(sys.nu(), kBlock + 1),
        Y_(sys.ny(), kBlock) {}

  // y (samples × p) = this part's output; its states into their columns of `states` if given.
  void run(const Matrix& u, const Vector& x0, Matrix& y, Matrix* states) {
    const Index N = u.rows(), n = C_.cols();
    Vector x = Vector::Zero(n);
    for (Index i = 0; i < n && x0.size() > 0; ++i) x(i) = x0(blocks_.order[i]);
    for (Index k0 = 0; k0 < N; k0 += kBlock) {
      const Index L = std::min(kBlock, N - k0);
      const Index available = std::min(L + 1, N - k0);  // u[k0 .. k0+L], clipped at the end
      U_.leftCols(available) = u.middleRows(k0, available).transpose();
      X_.col(0) = x;
      if (!inputs_in_step_) form_input_terms(L, available);
      for (Index i = 0; i + 1 < L; ++i) advance(i, X_.col(i + 1).data());
      if (k0 + L < N) advance(L - 1, x.data());
      Y_.leftCols(L).noalias() = C_ * X_.leftCols(L);
      if (D_.size() > 0) Y_.leftCols(L).noalias() += D_ * U_.leftCols(L);
      y.middleRows(k0, L) = Y_.leftCols(L).transpose();
      if (states != nullptr) store_states(*states, k0, L);
    }
  }

 private:
  // W[:, i] = Γ0 u[k0+i] + Γ1 u[k0+i+1]; the last column of the last block has no u[k+1] and is
  // never used.
  void form_input_terms(Index L, Index available) {
    W_.leftCols(L).noalias() = Gamma0_ * U_.leftCols(L);
    if (Gamma1_.rows() > 0 && available > 1)
      W_.leftCols(available - 1).noalias() += Gamma1_ * U_.middleCols(1, available - 1);
  }

  // next = x[k+1] from sample i = k − k0 of the block: Φ x[k] + Γ0 u[k] + Γ1 u[k+1] (u[k+1] is in
  // U_ whenever a step is taken).
  void advance(Index i, double* next) const {
    step(X_.col(i).data(), next);
    if (!inputs_in_step_) {
      Eigen::Map<Vector>(next, X_.rows()) += W_.col(i);
      return;
    }
    // [u[k]; u[k+1]] are adjacent columns of U_: one product with [Γ0 Γ1].
    Eigen::Map<Vector>(next, X_.rows()).noalias() +=
        Gamma01_ * Eigen::Map<const Vector>(U_.col(i).data(), Gamma01_.cols());
  }

  // [Γ0 Γ1], or Γ0 for a zero-order hold.
  static Matrix stacked(const Matrix& Gamma0, const Matrix& Gamma1) {
    if (Gamma1.size() == 0) return Gamma0;
    Matrix both(Gamma0.rows(), 2 * Gamma0.cols());
    both << Gamma0, Gamma1;
    return both;
  }

  // next = Φ x, block by block (the arrays do not overlap).
  void step(const double* __restrict x, double* __restrict next) const {
    const Index S = blocks_.singles.size(), P = blocks_.p11.size();
    const double* a = blocks_.singles.data();
    for (Index i = 0; i < S; ++i) next[i] = a[i] * x[i];
    const double *p11 = blocks_.p11.data(), *p21 = blocks_.p21.data();
    const double *p12 = blocks_.p12.data(), *p22 = blocks_.p22.data();
    const Index first = S, second = S + P;
    for (Index k = 0; k < P; ++k) {
      next[first + k] = p11[k] * x[first + k] + p12[k] * x[second + k];
      next[second + k] = p21[k] * x[first + k] + p22[k] * x[second + k];
    }
    Index offset = S + 2 * P;
    for (const Matrix& block : blocks_.larger) {
      const Index b = block.rows();
      Eigen::Map<Vector>(next + offset, b).noalias() =
          block * Eigen::Map<const Vector>(x + offset, b);
      offset += b;
    }
  }

  void store_states(Matrix& states, Index k0, Index L) const {
    for (Index i = 0; i < X_.rows(); ++i)
      states.col(blocks_.order[i]).segment(k0, L) = X_.row(i).head(L).transpose();
  }

  BlockDiagonal blocks_;
  Matrix C_, D_, Gamma0_, Gamma1_;
  bool inputs_in_step_;
  Matrix Gamma01_;        // [Γ0 Γ1] when the steps form the input terms
  Matrix X_, W_, U_, Y_;  // W_: Γ0 u + Γ1 u of a block, when not formed in the steps
};

// The model's own matrices for a discrete model, and for a single sample (h = 0), which takes
// no step; the sampled hold otherwise.
SampledHold recurrence(const StateSpace& sys, double h, InputHold hold) {
  if (sys.is_discrete() || h == 0.0) return {sys.A(), sys.B(), Matrix()};
  return sampled_hold(sys.A(), sys.B(), h,
                      hold == InputHold::foh ? Discretization::foh : Discretization::zoh);
}

}  // namespace

SimulationResult lsim(const StateSpace& sys, const Matrix& u, const Vector& t,
                      const LsimOptions& options) {
  require_input(sys, u, t, options.x0);
  const double h = grid_step(sys, t);
  const SampledHold hold = recurrence(sys, h, options.hold);
  const Groups groups = coupled_groups(hold.Phi);
  const int threads = thread_count(options, t.size(), sys.nx(), groups.size());
  const std::vector<Groups> parts = deal(groups, threads);
  SimulationResult result{t, Matrix(t.size(), sys.ny()),
                          options.keep_states ? Matrix(t.size(), sys.nx()) : Matrix()};
  std::vector<Matrix> shares(parts.size() - 1, Matrix(t.size(), sys.ny()));
  run_tasks(threads, [&](int part) {
    Propagator propagator(hold, sys, parts[std::size_t(part)], part == 0);
    Matrix& y = part == 0 ? result.y : shares[std::size_t(part - 1)];
    propagator.run(u, options.x0, y, options.keep_states ? &result.x : nullptr);
  });
  for (const Matrix& share : shares) result.y += share;
  require<NumericalError>(result.y.allFinite() && result.x.allFinite(),
                          "lsim: the response overflows over {} samples (an unstable model?)",
                          t.size());
  return result;
}

TimeSeries lsim(const StateSpace& sys, const TimeSeries& input, const LsimOptions& options) {
  SimulationResult result = lsim(sys, input.values(), input.t(), options);
  return TimeSeries(std::move(result.t), std::move(result.y), sys.output_names());
}

}  // namespace quell
