// Test systems for the linalg tests: seeded random matrices, the thesis cantilever and seeded
// modal models.
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "quell/linalg/types.hpp"

namespace quell::testing {

// Entries independent N(0, 1/n) from a fixed seed: eigenvalues roughly in the unit disc.
inline Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, 1.0 / std::sqrt(double(std::max(rows, cols))));
  Matrix M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = normal(generator);
  return M;
}

// A random n×n matrix shifted so that its spectral abscissa is −margin (Hurwitz).
inline Matrix random_hurwitz(Eigen::Index n, unsigned seed, double margin = 0.1) {
  Matrix A = random_matrix(n, n, seed);
  const double abscissa = Eigen::EigenSolver<Matrix>(A, false).eigenvalues().real().maxCoeff();
  A -= (abscissa + margin) * Matrix::Identity(n, n);
  return A;
}

// A random n×n matrix scaled so that its spectral radius is `radius` (Schur-stable if < 1).
inline Matrix random_schur_stable(Eigen::Index n, unsigned seed, double radius = 0.9) {
  Matrix A = random_matrix(n, n, seed);
  return A * (radius / Eigen::EigenSolver<Matrix>(A, false).eigenvalues().cwiseAbs().maxCoeff());
}

struct ModalModel {
  Matrix A, B, C;
  Vector omega, b;  // the modal frequencies (rad/s) and the actuator's mode values
  double zeta;
};

// The thesis cantilever (40 states): 20 modes [0 1; −ω² −2ζω] with ζ = 5e-5 and ω from 51.2 to
// 5.19e4 rad/s, B the mode values at the actuator on the velocity rows, C = 2.2 on the
// displacement rows.
inline ModalModel thesis_cantilever() {
  ModalModel model;
  model.omega.resize(20);
  model.omega << 51.2, 320.9, 897.8, 1757, 2901, 4326, 6030, 8000, 10261, 12781, 15600, 18612,
      21900, 25500, 29300, 33300, 37600, 42100, 46900, 51900;
  model.b.resize(20);
  model.b << 1.19, -5.04, 8.34, -6.23, -2.57, 16.14, -29.71, 37.35, -34.24, 18.8, 6.22, -34.07,
      55.9, -63.55, 52.46, -23.66, -15.96, 55.26, -82.01, 86.73;
  model.zeta = 5e-5;
  const Eigen::Index n = 2 * model.omega.size();
  model.A = Matrix::Zero(n, n);
  model.B = Matrix::Zero(n, 1);
  model.C = Matrix::Zero(1, n);
  for (Eigen::Index i = 0; i < model.omega.size(); ++i) {
    const double w = model.omega(i);
    model.A(2 * i, 2 * i + 1) = 1.0;
    model.A(2 * i + 1, 2 * i) = -w * w;
    model.A(2 * i + 1, 2 * i + 1) = -2.0 * model.zeta * w;
    model.B(2 * i + 1, 0) = model.b(i);
    model.C(0, 2 * i) = 2.2;
  }
  return model;
}

// A seeded modal model like the benchmarks' "mild" ones (bench/compare_octave_lqr.sh): `modes`
// blocks [0 1; −ω² −2ζω] with ζ = 0.02 and ω log-spaced over 50 .. 500 rad/s, B (one input) on
// the velocity rows and C (one output) on the displacement rows, N(0, 1) entries.
inline ModalModel mild_modal_model(Eigen::Index modes, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  ModalModel model;
  model.zeta = 0.02;
  model.omega.resize(modes);
  model.b.resize(modes);
  const Eigen::Index n = 2 * modes;
  model.A = Matrix::Zero(n, n);
  model.B = Matrix::Zero(n, 1);
  model.C = Matrix::Zero(1, n);
  for (Eigen::Index i = 0; i < modes; ++i) {
    const double w =
        50.0 * std::pow(10.0, double(i) / double(std::max<Eigen::Index>(1, modes - 1)));
    model.omega(i) = w;
    model.b(i) = normal(generator);
    model.A(2 * i, 2 * i + 1) = 1.0;
    model.A(2 * i + 1, 2 * i) = -w * w;
    model.A(2 * i + 1, 2 * i + 1) = -2.0 * model.zeta * w;
    model.B(2 * i + 1, 0) = model.b(i);
    model.C(0, 2 * i) = normal(generator);
  }
  return model;
}

}  // namespace quell::testing
