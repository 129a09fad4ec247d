// Seeded modal models of the tests and benchmarks (quell_test/modal_models.hpp): the 2×2 modal
// blocks of thesis section 3.8.
#include "quell_test/modal_models.hpp"

#include <Eigen/LU>
#include <cmath>
#include <random>

namespace quell::testing {
namespace {

constexpr double kThesisLikeZeta = 5e-5;  // thesis section 3.8
constexpr unsigned kThesisLikeSeed = 42;

// ω_k = 50·1000^(k/(modes−1)) rad/s: the thesis-like spread 50 .. 5e4 rad/s.
Vector log_spaced_omega(Eigen::Index modes) {
  Vector omega(modes);
  for (Eigen::Index k = 0; k < modes; ++k)
    omega(k) = 50.0 * std::pow(1e3, double(k) / double(modes - 1));
  return omega;
}

}  // namespace

StateSpace single_mode(double omega, double zeta, double b, double c) {
  Matrix B(2, 1), C(1, 2);
  B << 0.0, b;
  C << c, 0.0;
  return modal_model(Vector::Constant(1, omega), zeta, B, C);
}

StateSpace modal_model(const Vector& omega, double zeta, const Matrix& B, const Matrix& C) {
  const Eigen::Index n = 2 * omega.size();
  Matrix A = Matrix::Zero(n, n);
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    const double w = omega(k);
    A.block<2, 2>(2 * k, 2 * k) << 0.0, 1.0, -w * w, -2.0 * zeta * w;
  }
  return StateSpace(A, B, C);
}

StateSpace random_modal_model(Eigen::Index modes, double zeta, double wmin, double wmax,
                              Eigen::Index inputs, Eigen::Index outputs, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> exponent(std::log(wmin), std::log(wmax));
  std::normal_distribution<double> normal;
  Vector omega(modes);
  for (auto& w : omega) w = std::exp(exponent(generator));
  Matrix B(2 * modes, inputs), C(outputs, 2 * modes);
  for (auto& x : B.reshaped()) x = normal(generator);
  for (auto& x : C.reshaped()) x = normal(generator);
  return modal_model(omega, zeta, B, C);
}

StateSpace similarity_transformed(const StateSpace& sys, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, 0.1 / std::sqrt(double(sys.nx())));
  Matrix T = Matrix::Identity(sys.nx(), sys.nx());
  for (auto& x : T.reshaped()) x += normal(generator);
  const Eigen::PartialPivLU<Matrix> lu(T);
  return StateSpace(lu.solve(sys.A() * T), lu.solve(sys.B()), sys.C() * T, sys.D(), sys.Ts());
}

StateSpace states_scaled(const StateSpace& sys, double lo, double hi) {
  const Vector t =
      Vector::LinSpaced(sys.nx(), lo, hi).unaryExpr([](double e) { return std::pow(10.0, e); });
  return StateSpace(t.cwiseInverse().asDiagonal() * sys.A() * t.asDiagonal(),
                    t.cwiseInverse().asDiagonal() * sys.B(), sys.C() * t.asDiagonal(), sys.D(),
                    sys.Ts());
}

StateSpace thesis_like_model(Eigen::Index states, Eigen::Index inputs, Eigen::Index outputs) {
  const Eigen::Index modes = states / 2;
  std::mt19937 generator(kThesisLikeSeed);
  std::normal_distribution<double> normal;
  Matrix B = Matrix::Zero(states, inputs), C = Matrix::Zero(outputs, states);
  for (Eigen::Index k = 0; k < modes; ++k) {
    for (Eigen::Index j = 0; j < inputs; ++j) B(2 * k + 1, j) = normal(generator);
    for (Eigen::Index i = 0; i < outputs; ++i) C(i, 2 * k) = normal(generator);
  }
  return modal_model(log_spaced_omega(modes), kThesisLikeZeta, B, C);
}

StateSpace thesis_like_model_dense_io(Eigen::Index modes, Eigen::Index inputs,
                                      Eigen::Index outputs) {
  std::mt19937 generator(kThesisLikeSeed);
  std::normal_distribution<double> normal;
  Matrix B(2 * modes, inputs), C(outputs, 2 * modes);
  for (auto& x : B.reshaped()) x = normal(generator);
  for (auto& x : C.reshaped()) x = normal(generator);
  return modal_model(log_spaced_omega(modes), kThesisLikeZeta, B, C);
}

}  // namespace quell::testing
