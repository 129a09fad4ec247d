// Benchmark models shaped like the thesis's: unscaled modal models (ζ = 5e-5, ω log-spread over
// 50 .. 5e4 rad/s), inputs on the velocity states and outputs on the positions, entries drawn
// from a seeded normal distribution.
#pragma once

#include <cmath>
#include <random>

#include "quell/lti/state_space.hpp"

namespace quell::bench {

inline StateSpace thesis_like_model(Eigen::Index states, Eigen::Index inputs,
                                    Eigen::Index outputs) {
  constexpr double zeta = 5e-5;
  const Eigen::Index modes = states / 2;
  std::mt19937 generator(42);
  std::normal_distribution<double> normal;
  Matrix A = Matrix::Zero(states, states), B = Matrix::Zero(states, inputs);
  Matrix C = Matrix::Zero(outputs, states);
  for (Eigen::Index k = 0; k < modes; ++k) {
    const double w = 50.0 * std::pow(1e3, double(k) / double(modes - 1));
    A.block<2, 2>(2 * k, 2 * k) << 0.0, 1.0, -w * w, -2.0 * zeta * w;
    for (Eigen::Index j = 0; j < inputs; ++j) B(2 * k + 1, j) = normal(generator);
    for (Eigen::Index i = 0; i < outputs; ++i) C(i, 2 * k) = normal(generator);
  }
  return StateSpace(A, B, C);
}

}  // namespace quell::bench
