// The exact LFT of a second-order model whose mass, damping or stiffness matrix depends affinely
// on real parameters (Zhou, Doyle & Glover, "Robust and Optimal Control", 1996, §10.2): with
// Eᵢ = Uᵢ Wᵢᵀ (the eigen-decomposition of the symmetric pattern, rᵢ = its rank) and pᵢ = cᵢ + δᵢhᵢ,
//   M_c q̈ + C_c q̇ + K_c q = F u − Σ Uᵢ wᵢ,  wᵢ = δᵢ zᵢ,
//   zᵢ = hᵢ Wᵢᵀ q (stiffness), hᵢ Wᵢᵀ q̇ (damping) or hᵢ Wᵢᵀ q̈ (mass),
// so closing w = Δ z gives (M_c + Σ δᵢhᵢEᵢ) q̈ + (C_c + …) q̇ + (K_c + …) q = F u exactly. An
// actuator gain pᵢ of input j: F_c e_j = (cᵢ/pᵢ⁰) F e_j, Uᵢ = −F e_j, zᵢ = (hᵢ/pᵢ⁰) u_j (a
// feedthrough), so that the input's column is (pᵢ/pᵢ⁰) F e_j.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>

#include "quell/base/error.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell {
namespace {

// A pattern's eigenvalues below this (relative to its largest) are rounding: the rank counts
// the others.
constexpr double kRankTolerance = 1e-12;

struct Factor {
  Matrix U, W;  // E = U Wᵀ, n×r
};

Factor factor_pattern(const Matrix& E, const std::string& name) {
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(0.5 * (E + E.transpose()));
  const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
  require(largest > 0.0, "uncertain_second_order: the pattern of '{}' is zero", name);
  Factor f;
  for (Eigen::Index k = 0; k < E.rows(); ++k) {
    if (std::abs(eig.eigenvalues()(k)) <= kRankTolerance * largest) continue;
    f.U.conservativeResize(E.rows(), f.U.cols() + 1);
    f.W.conservativeResize(E.rows(), f.W.cols() + 1);
    f.U.col(f.U.cols() - 1) = eig.eigenvalues()(k) * eig.eigenvectors().col(k);
    f.W.col(f.W.cols() - 1) = eig.eigenvectors().col(k);
  }
  return f;
}

}  // namespace

AffineParameter lumped_mass(UncertainParameter parameter, const std::vector<Eigen::Index>& dofs,
                            Eigen::Index n) {
  require(!dofs.empty(), "lumped_mass '{}': no DOFs", parameter.name);
  Matrix E = Matrix::Zero(n, n);
  for (const Eigen::Index dof : dofs) {
    require(dof >= 0 && dof < n, "lumped_mass '{}': DOF {} is not in 0..{}", parameter.name, dof,
            n - 1);
    E(dof, dof) = 1.0;
  }
  return {.parameter = std::move(parameter), .target = AffineTarget::mass, .pattern = E};
}

AffineParameter spring(UncertainParameter parameter, Eigen::Index a, Eigen::Index b,
                       Eigen::Index n) {
  require(a >= 0 && a < n && b >= -1 && b < n && a != b,
          "spring '{}': DOFs {} and {} (expected two different DOFs in 0..{}, or −1 for ground)",
          parameter.name, a, b, n - 1);
  Vector e = Vector::Zero(n);
  e(a) = 1.0;
  if (b >= 0) e(b) = -1.0;
  return {.parameter = std::move(parameter),
          .target = AffineTarget::stiffness,
          .pattern = e * e.transpose()};
}

AffineParameter actuator_gain(UncertainParameter parameter, Eigen::Index input) {
  return {.parameter = std::move(parameter), .target = AffineTarget::input, .input = input};
}

BlockStructure UncertainModel::blocks() const {
  BlockStructure blocks;
  for (const int r : repetitions)
    blocks.push_back({.kind = BlockKind::repeated_real, .rows = r, .cols = r});
  for (Eigen::Index j = 0; j < delay_channels(); ++j)
    blocks.push_back({.kind = BlockKind::full_complex, .rows = 1, .cols = 1});
  return blocks;
}

Eigen::Index UncertainModel::perturbation_size() const {
  Eigen::Index sum = delay_channels();
  for (const int r : repetitions) sum += r;
  return sum;
}

Eigen::Index UncertainModel::delay_channels() const {
  Eigen::Index sum = 0;
  for (const LoopDelay& d : delays) sum += Eigen::Index(d.inputs.size());
  return sum;
}

UncertainModel uncertain_second_order(const SecondOrderSystem& system,
                                      const std::vector<AffineParameter>& parameters) {
  check(system);
  require(system.base_displacement.isZero(0.0) && system.base_velocity.isZero(0.0) &&
              system.base_acceleration.isZero(0.0),
          "uncertain_second_order: base-motion outputs are not supported (expected zero "
          "base_displacement, base_velocity, base_acceleration)");
  const Eigen::Index n = system.n(), m = system.nu(), p = system.ny();
  Matrix M = Matrix(system.M), damping = Matrix(system.C), K = Matrix(system.K), F = system.F;
  const auto target = [&](AffineTarget t) -> Matrix& {
    return t == AffineTarget::mass ? M : t == AffineTarget::damping ? damping : K;
  };
  std::vector<UncertainParameter> uncertain;
  std::vector<int> repetitions;
  std::vector<Factor> factors;
  Eigen::Index R = 0;
  for (const AffineParameter& a : parameters) {
    if (a.target == AffineTarget::input) {
      const UncertainParameter& g = a.parameter;
      require(a.input >= 0 && a.input < m,
              "uncertain_second_order: the actuator gain '{}' is of input {} (expected 0..{})",
              g.name, a.input, m - 1);
      require(g.nominal != 0.0,
              "uncertain_second_order: the actuator gain '{}' has the nominal 0 (expected the "
              "model's gain relative to it, e.g. 1)",
              g.name);
      factors.push_back({.U = -system.F.col(a.input), .W = Matrix()});
      F.col(a.input) *= g.center() / g.nominal;  // the LFT at the centre of the range
      uncertain.push_back(g);
      repetitions.push_back(1);
      R += 1;
      continue;
    }
    require(a.pattern.rows() == n && a.pattern.cols() == n,
            "uncertain_second_order: the pattern of '{}' is {}x{} (expected {}x{})",
            a.parameter.name, a.pattern.rows(), a.pattern.cols(), n, n);
    require((a.pattern - a.pattern.transpose()).cwiseAbs().maxCoeff() <=
                kRankTolerance * a.pattern.cwiseAbs().maxCoeff(),
            "uncertain_second_order: the pattern of '{}' is not symmetric", a.parameter.name);
    // The LFT is built at the centre of the range: M_c = M₀ + (c − p⁰)E.
    const double shift = a.parameter.center() - a.parameter.nominal;
    target(a.target) += shift * a.pattern;
    factors.push_back(factor_pattern(a.pattern, a.parameter.name));
    uncertain.push_back(a.parameter);
    repetitions.push_back(static_cast<int>(factors.back().U.cols()));
    R += factors.back().U.cols();
  }
  const Eigen::PartialPivLU<Matrix> mass(M);
  require(std::abs(mass.determinant()) > 0.0 && mass.rcond() > 1e-14,
          "uncertain_second_order: the mass matrix is singular at the centre of the ranges");
  Matrix U(n, R);
  for (std::size_t i = 0, at = 0; i < factors.size(); at += factors[i].U.cols(), ++i)
    U.middleCols(Eigen::Index(at), factors[i].U.cols()) = factors[i].U;
  // q̈ = Ax·[q; q̇] + Ain·[w; u].
  Matrix Ax(n, 2 * n), Ain(n, R + m);
  Ax << -mass.solve(K), -mass.solve(damping);
  // (No w channels without parameters, as for a loop delay alone: Eigen's triangular solve takes
  // the first entry of its right-hand side, which an n×0 matrix does not have.)
  if (R > 0) Ain.leftCols(R) = -mass.solve(U);
  Ain.rightCols(m) = mass.solve(F);
  Matrix A = Matrix::Zero(2 * n, 2 * n), B = Matrix::Zero(2 * n, R + m);
  A.topRightCorner(n, n).setIdentity();
  A.bottomRows(n) = Ax;
  B.bottomRows(n) = Ain;
  Matrix C = Matrix::Zero(R + p, 2 * n), D = Matrix::Zero(R + p, R + m);
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const UncertainParameter& pi = parameters[i].parameter;
    if (parameters[i].target == AffineTarget::input) {
      D(row++, R + parameters[i].input) = pi.half_range() / pi.nominal;
      continue;
    }
    const Eigen::Index r = factors[i].W.cols();
    const Matrix hWt = pi.half_range() * factors[i].W.transpose();
    if (parameters[i].target == AffineTarget::stiffness) {
      C.block(row, 0, r, n) = hWt;
    } else if (parameters[i].target == AffineTarget::damping) {
      C.block(row, n, r, n) = hWt;
    } else {
      C.middleRows(row, r) = hWt * Ax;
      D.middleRows(row, r) = hWt * Ain;
    }
    row += r;
  }
  C.bottomRows(p) << system.Cd + system.Ca * Ax.leftCols(n),
      system.Cv + system.Ca * Ax.rightCols(n);
  D.bottomRows(p) = system.Ca * Ain;
  return {.P = StateSpace(A, B, C, D),
          .parameters = std::move(uncertain),
          .repetitions = std::move(repetitions)};
}

}  // namespace quell
