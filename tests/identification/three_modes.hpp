// The oracle of the modal-parameter tests: three seeded modes with known natural frequencies,
// damping ratios and shapes at three sensors (Ewins, Modal Testing, §2.3: x = [q; q̇],
// q̈ + 2ZΩ q̇ + Ω² q = Φᵀ F u, y = Φ q), sampled by zero-order hold and driven by seeded white
// noise. The eigenvector of s_i is [e_i; s_i e_i], so its shape at the sensors is column i of Φ.
// Also the exact Markov parameters (impulse response) of a sampled system, the ERA tests' oracle.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "quell/lti/c2d.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell::testing {

// The first `count` Markov parameters of a discrete system: h₀ = D, h_k = C A^{k−1} B.
inline std::vector<Matrix> markov_parameters_of(const StateSpace& sys, int count) {
  std::vector<Matrix> h{sys.D()};
  Matrix AkB = sys.B();
  for (int k = 1; k < count; ++k, AkB = sys.A() * AkB) h.push_back(sys.C() * AkB);
  return h;
}

struct ThreeModes {
  static constexpr double Ts = 0.005;  // 200 Hz, 15× the highest mode
  std::array<double, 3> frequency_hz{3.0, 7.5, 13.0};
  std::array<double, 3> damping{0.02, 0.015, 0.03};
  Matrix shapes;  // sensors × modes, seeded
  StateSpace model = StateSpace::gain(Matrix::Zero(3, 1));

  explicit ThreeModes(unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    shapes = Matrix::NullaryExpr(3, 3, [&] { return normal(rng); });
    const Matrix force = Matrix::NullaryExpr(3, 1, [&] { return normal(rng); });
    Matrix A = Matrix::Zero(6, 6), B = Matrix::Zero(6, 1), C = Matrix::Zero(3, 6);
    A.topRightCorner(3, 3).setIdentity();
    for (int i = 0; i < 3; ++i) {
      const double w = 2 * std::numbers::pi * frequency_hz[std::size_t(i)];
      A(3 + i, i) = -w * w;
      A(3 + i, 3 + i) = -2 * damping[std::size_t(i)] * w;
    }
    B.bottomRows(3) = shapes.transpose() * force;
    C.leftCols(3) = shapes;
    model = c2d(StateSpace(A, B, C, Matrix::Zero(3, 1)), Ts);
  }

  // Column i of Φ scaled to its largest entry 1, as modal_parameters normalizes.
  Vector normalized_shape(int i) const {
    Eigen::Index largest = 0;
    shapes.col(i).cwiseAbs().maxCoeff(&largest);
    return shapes.col(i) / shapes(largest, i);
  }

  // The sensors' response to `samples` of seeded white noise, and that input.
  SimulationResult record(Eigen::Index samples, Matrix& u, unsigned seed = 11) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    u = Matrix::NullaryExpr(samples, 1, [&] { return normal(rng); });
    return lsim(model, u, Vector::LinSpaced(samples, 0.0, Ts * double(samples - 1)));
  }
};

}  // namespace quell::testing
