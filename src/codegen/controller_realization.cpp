// Realizations of a controller for float32 arithmetic. Modal: the real block-diagonal form from
// the eigendecomposition (Golub & Van Loan, Matrix Computations, 4th ed., §7.4.1, the real
// Schur/block-diagonal form; Gevers & Li, Parametrizations in Control, Estimation and Filtering
// Problems, 1993, ch. 6, on coefficient sensitivity of block-diagonal forms), each block scaled so
// that its rows of B and columns of C have equal norms. Balanced: the split-off marginal part and
// the balanced stable part of quell::reduce_controller at full order (Laub et al. 1987). The
// similarity is applied to the continuous controller: it commutes with c2d (e^{T⁻¹AT} = T⁻¹e^{A}T,
// and the bilinear map with its √(2α) split maps balanced to balanced, Al-Saggaf & Franklin,
// IEEE TAC 32(9), 1987).
#include "quell/codegen/controller_realization.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/control/controller_reduction.hpp"
#include "quell/reduction/balreal.hpp"

namespace quell::codegen {
namespace {

// Above this the eigenvector basis loses more than 10 of the 16 digits: the poles are nearly
// defective and the block-diagonal form is not a good realization.
constexpr double kMaxModalCondition = 1e10;

struct Similarity {
  Matrix T;  // x = T x̃
  std::vector<Eigen::Index> blocks;
  std::vector<Complex> block_poles;  // one per block (the upper of a pair)
};

// Real eigenvectors of two real poles closer than this in angle (|cos| above) make the basis
// ill-conditioned (a nearly defective pair): they share one 2×2 block.
constexpr double kParallelCosine = 0.99;

bool nearly_parallel_real(const Eigen::EigenSolver<Matrix>& eig, Eigen::Index a, Eigen::Index b) {
  const ComplexVector& lambda = eig.eigenvalues();
  if (lambda[a].imag() != 0.0 || lambda[b].imag() != 0.0) return false;
  const Vector va = eig.eigenvectors().col(a).real().normalized();
  const Vector vb = eig.eigenvectors().col(b).real().normalized();
  return std::abs(va.dot(vb)) > kParallelCosine;
}

// Real eigenvectors for real poles, [Re v, Im v] for each pair a ± jb (A[vr vi] = [vr vi][a b;
// −b a]), blocks ordered by |λ|; a nearly defective real pair as one 2×2 block.
Similarity modal_basis(const Matrix& A) {
  const Eigen::EigenSolver<Matrix> eig(A);
  require<NumericalError>(eig.info() == Eigen::Success,
                          "realize_controller: the eigenvalues of the controller did not converge");
  const ComplexVector& lambda = eig.eigenvalues();
  std::vector<Eigen::Index> order;
  for (Eigen::Index k = 0; k < lambda.size(); ++k)
    if (lambda[k].imag() >= 0.0) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(lambda[a]) < std::abs(lambda[b]);
  });
  const Eigen::Index n = A.rows();
  Similarity s{Matrix(n, n), {}, {}};
  Eigen::Index column = 0;
  for (std::size_t o = 0; o < order.size(); ++o) {
    const Eigen::Index k = order[o];
    const Eigen::VectorXcd v = eig.eigenvectors().col(k);
    s.block_poles.push_back(lambda[k]);
    if (o + 1 < order.size() && nearly_parallel_real(eig, k, order[o + 1])) {
      // Two real poles with nearly parallel eigenvectors: one 2×2 block on an orthonormal basis
      // of their invariant plane instead of two ill-conditioned 1×1 blocks.
      const Eigen::Index k2 = order[++o];
      Matrix plane(n, 2);
      plane << v.real(), eig.eigenvectors().col(k2).real();
      const Matrix Q = Eigen::HouseholderQR<Matrix>(plane).householderQ() * Matrix::Identity(n, 2);
      s.T.middleCols(column, 2) = Q;
      column += 2;
      s.blocks.push_back(2);
      if (lambda[k2].real() > lambda[k].real()) s.block_poles.back() = lambda[k2];
    } else if (lambda[k].imag() == 0.0) {
      s.T.col(column++) = v.real().normalized();
      s.blocks.push_back(1);
    } else {
      const double scale = v.norm();
      s.T.col(column++) = v.real() / scale;
      s.T.col(column++) = v.imag() / scale;
      s.blocks.push_back(2);
    }
  }
  require<NumericalError>(column == n, "realize_controller: {} of {} eigenvectors paired", column,
                          n);
  return s;
}

double condition_number(const Matrix& T) {
  if (T.size() == 0) return 1.0;
  const Vector sv = Eigen::JacobiSVD<Matrix>(T).singularValues();
  return sv[0] / sv[sv.size() - 1];
}

// Exact zeros outside the diagonal blocks (the transformed A is block diagonal up to rounding).
Matrix block_diagonal_part(const Matrix& A, const std::vector<Eigen::Index>& blocks) {
  Matrix result = Matrix::Zero(A.rows(), A.cols());
  Eigen::Index start = 0;
  for (const Eigen::Index size : blocks) {
    result.block(start, start, size, size) = A.block(start, start, size, size);
    start += size;
  }
  return result;
}

// Each block's rows of B divided and columns of C multiplied by √(‖B_b‖/‖C_b‖) (A_b unchanged).
void equalize_blocks(Matrix& B, Matrix& C, const std::vector<Eigen::Index>& blocks) {
  Eigen::Index start = 0;
  for (const Eigen::Index size : blocks) {
    const double b = B.middleRows(start, size).norm(), c = C.middleCols(start, size).norm();
    if (b > 0.0 && c > 0.0) {
      const double s = std::sqrt(b / c);
      B.middleRows(start, size) /= s;
      C.middleCols(start, size) *= s;
    }
    start += size;
  }
}

bool is_marginal(Complex pole, bool discrete, double Ts, double margin) {
  return discrete ? std::abs(pole) >= std::exp(-margin * Ts) : pole.real() >= -margin;
}

ControllerRealization modal_realization(const StateSpace& K, double margin) {
  const Similarity s = modal_basis(K.A());
  const double condition = condition_number(s.T);
  require<NumericalError>(condition <= kMaxModalCondition,
                          "realize_controller: the modal basis has condition {:.3g} (> {:.0e}: "
                          "nearly repeated poles); use the balanced realization",
                          condition, kMaxModalCondition);
  const Eigen::PartialPivLU<Matrix> lu(s.T);
  Matrix B = lu.solve(K.B()), C = K.C() * s.T;
  equalize_blocks(B, C, s.blocks);
  const StateSpace modal(block_diagonal_part(lu.solve(K.A() * s.T), s.blocks), B, C, K.D(), K.Ts());
  ControllerRealization r{
      .controller = modal.with_signals_of(K).with_state_names(numbered_names("m", K.nx())),
      .form = RealizationForm::modal,
      .blocks = s.blocks,
      .transformation_condition = condition};
  for (std::size_t b = 0; b < s.blocks.size(); ++b)
    r.integrating.insert(r.integrating.end(), std::size_t(s.blocks[b]),
                         is_marginal(s.block_poles[b], K.is_discrete(), K.Ts(), margin));
  return r;
}

ControllerRealization balanced_realization(const StateSpace& K, double margin) {
  ControllerRealization r{.controller = K, .form = RealizationForm::balanced};
  Eigen::Index kept = 0;
  if (K.is_discrete()) {
    require(stability(K) == Stability::stable,
            "realize_controller: the balanced form of a discrete controller needs a stable "
            "one (found {}); use the modal form or give the continuous controller",
            to_string(stability(K)));
    r.controller = balreal(K).sys.with_signals_of(K);
  } else if (K.nx() > 0) {
    const ControllerReduction split = reduce_controller(
        K, {.method = ModredMethod::truncate, .order = K.nx(), .stability_margin = margin});
    kept = split.split_off_states;
    r.controller = split.controller.with_state_names(numbered_names("b", K.nx()));
  }
  for (const Eigen::Index size : {kept, K.nx() - kept})
    if (size > 0) r.blocks.push_back(size);
  r.integrating.assign(std::size_t(K.nx()), false);
  std::fill_n(r.integrating.begin(), kept, true);
  r.controller = StateSpace(block_diagonal_part(r.controller.A(), r.blocks), r.controller.B(),
                            r.controller.C(), r.controller.D(), r.controller.Ts())
                     .with_signals_of(K)
                     .with_state_names(r.controller.state_names());
  return r;
}

void check_options(const StateSpace& K, const RealizationOptions& o) {
  require(std::isfinite(o.stability_margin) && o.stability_margin >= 0.0,
          "realize_controller: stability_margin must be finite and >= 0, found {}",
          o.stability_margin);
  if (K.is_discrete()) {
    require(o.Ts == 0.0 || o.Ts == K.Ts(),
            "realize_controller: the controller is discrete with Ts = {} s, a sample time of {} s "
            "was asked for",
            K.Ts(), o.Ts);
    return;
  }
  require(std::isfinite(o.Ts) && o.Ts > 0.0,
          "realize_controller: the controller is continuous: a sample time Ts > 0 is needed, "
          "found {}",
          o.Ts);
  const double limit = max_sample_time(K);
  require(o.Ts < limit,
          "realize_controller: Ts = {} s violates Nyquist for the fastest controller pole "
          "(|lambda| = {:.6g} rad/s): Ts must be < pi/|lambda| = {:.6g} s",
          o.Ts, std::numbers::pi / limit, limit);
}

}  // namespace

RealizationForm parse_realization_form(std::string_view name) {
  if (name == "balanced") return RealizationForm::balanced;
  if (name == "modal") return RealizationForm::modal;
  throw InvalidArgument(
      fmt::format("realization: unknown form '{}', expected one of balanced, modal", name));
}

const char* to_string(RealizationForm form) {
  return form == RealizationForm::balanced ? "balanced" : "modal";
}

double max_sample_time(const StateSpace& continuous_controller) {
  const ComplexVector p = poles(continuous_controller);
  const double fastest = p.size() > 0 ? p.cwiseAbs().maxCoeff() : 0.0;
  return fastest > 0.0 ? std::numbers::pi / fastest : std::numeric_limits<double>::infinity();
}

ControllerRealization realize_controller(const StateSpace& controller,
                                         const RealizationOptions& options) {
  check_options(controller, options);
  const bool modal = options.form == RealizationForm::modal;
  ControllerRealization r = modal ? modal_realization(controller, options.stability_margin)
                                  : balanced_realization(controller, options.stability_margin);
  if (controller.is_discrete()) return r;
  r.continuous_poles = poles(controller);
  const StateSpace discrete = c2d(r.controller, options.Ts, options.discretization);
  r.controller = StateSpace(block_diagonal_part(discrete.A(), r.blocks), discrete.B(), discrete.C(),
                            discrete.D(), discrete.Ts())
                     .with_signals_of(controller)
                     .with_state_names(r.controller.state_names());
  return r;
}

}  // namespace quell::codegen
