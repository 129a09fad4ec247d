// Google Benchmarks of the linalg module: Lyapunov and Riccati solvers and expm on seeded
// lightly damped modal systems (the thesis structure: 2×2 blocks [0 1; −ω² −2ζω], ζ = 5e-5); the
// SVD (all vectors, values only, 12 leading pairs) and the Cholesky factor of random matrices;
// the SB10YD minimum-phase fit of a D scale's magnitude (100 frequencies, orders 2 and 4).
#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>
#include <random>

#include "quell/linalg/cholesky.hpp"
#include "quell/linalg/expm.hpp"
#include "quell/linalg/generalized_lyap.hpp"
#include "quell/linalg/lyap.hpp"
#include "quell/linalg/minimum_phase_fit.hpp"
#include "quell/linalg/riccati.hpp"
#include "quell/linalg/svd.hpp"
#include "quell/linalg/sylvester.hpp"

namespace {

using quell::Matrix;

struct ModalSystem {
  Matrix A, B, C;
};

// n/2 modes, ω log-spaced from 50 to 5e4 rad/s (to 50·omega_span), ζ = 5e-5 (or zeta), random
// actuator and sensor values.
ModalSystem modal_system(Eigen::Index n, Eigen::Index m, double zeta = 5e-5,
                         double omega_span = 1e3) {
  std::mt19937 generator(2026);
  std::normal_distribution<double> normal;
  const Eigen::Index modes = n / 2;
  ModalSystem s{Matrix::Zero(n, n), Matrix::Zero(n, m), Matrix::Zero(1, n)};
  for (Eigen::Index i = 0; i < modes; ++i) {
    const double omega =
        50.0 * std::pow(omega_span, double(i) / double(std::max<Eigen::Index>(1, modes - 1)));
    s.A(2 * i, 2 * i + 1) = 1.0;
    s.A(2 * i + 1, 2 * i) = -omega * omega;
    s.A(2 * i + 1, 2 * i + 1) = -2.0 * zeta * omega;
    for (Eigen::Index j = 0; j < m; ++j) s.B(2 * i + 1, j) = normal(generator);
    s.C(0, 2 * i) = normal(generator);
  }
  return s;
}

void BM_lyap(benchmark::State& state) {
  const ModalSystem s = modal_system(state.range(0), 1);
  const Matrix Q = s.B * s.B.transpose();
  for (auto _ : state) benchmark::DoNotOptimize(quell::lyap(s.A, Q));
}
BENCHMARK(BM_lyap)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_lyapchol(benchmark::State& state) {
  const ModalSystem s = modal_system(state.range(0), 1);
  for (auto _ : state) benchmark::DoNotOptimize(quell::lyapchol(s.A, s.B));
}
BENCHMARK(BM_lyapchol)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_care(benchmark::State& state) {
  const ModalSystem s = modal_system(state.range(0), 1);
  const Eigen::Index n = s.A.rows();
  const Matrix Q = 1e6 * s.C.transpose() * s.C + 1e-6 * Matrix::Identity(n, n);
  const Matrix R = Matrix::Identity(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(quell::care(s.A, s.B, Q, R));
}
BENCHMARK(BM_care)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);
// The size (800 states, seconds per solve): one iteration is enough.
BENCHMARK(BM_care)->Arg(800)->Iterations(1)->Unit(benchmark::kSecond);

// The "mild" models of bench/compare_octave_lqr.sh (ζ = 0.02, ω 50 .. 500 rad/s, Q = 1e6·CᵀC,
// R = 1), where Octave's lqr succeeds: the Schur solution needs no Newton step there.
void BM_care_mild(benchmark::State& state) {
  const ModalSystem s = modal_system(state.range(0), 1, 0.02, 10.0);
  const Matrix Q = 1e6 * s.C.transpose() * s.C;
  const Matrix R = Matrix::Identity(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(quell::care(s.A, s.B, Q, R));
}
BENCHMARK(BM_care_mild)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_care_mild)->Arg(800)->Iterations(1)->Unit(benchmark::kSecond);

void BM_dare(benchmark::State& state) {
  const ModalSystem s = modal_system(state.range(0), 1);
  const Eigen::Index n = s.A.rows();
  const Matrix Ad = quell::expm(s.A * 1e-5);  // 10 µs sampling
  const Matrix Q = s.C.transpose() * s.C + 1e-6 * Matrix::Identity(n, n);
  const Matrix R = Matrix::Identity(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(quell::dare(Ad, 1e-5 * s.B, Q, R));
}
BENCHMARK(BM_dare)->Arg(40)->Unit(benchmark::kMillisecond);

void BM_expm(benchmark::State& state) {
  const ModalSystem s = modal_system(state.range(0), 1);
  const Matrix M = s.A * 1e-4;
  for (auto _ : state) benchmark::DoNotOptimize(quell::expm(M));
}
BENCHMARK(BM_expm)->Arg(60)->Unit(benchmark::kMillisecond);

// The square-root balancing's dense steps at n = 200 and 800: full SVD, values only, values and 12
// leading pairs (reduction to 10 states), Cholesky.
Matrix seeded_square(Eigen::Index n) {
  std::srand(2026);
  return Matrix::Random(n, n);
}

void BM_svd_full(benchmark::State& state) {
  const Matrix A = seeded_square(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(quell::svd(A, true));
}
BENCHMARK(BM_svd_full)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);

void BM_svd_values(benchmark::State& state) {
  const Matrix A = seeded_square(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(quell::svd(A, false));
}
BENCHMARK(BM_svd_values)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);

void BM_svd_leading12(benchmark::State& state) {
  const Matrix A = seeded_square(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(quell::svd_leading(A, 12));
}
BENCHMARK(BM_svd_leading12)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);

void BM_cholesky(benchmark::State& state) {
  const Matrix R = seeded_square(state.range(0));
  const Matrix W = R * R.transpose() + Matrix::Identity(R.rows(), R.rows());
  for (auto _ : state) benchmark::DoNotOptimize(quell::cholesky_lower(W));
}
BENCHMARK(BM_cholesky)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// The Sylvester equation A X + X B + C = 0 (SB04MD) with a lightly damped modal A (n states)
// and a dense stable B (n/2 states); then its discrete form A X B − X + C = 0 (SB04QD) with
// random A and B of spectral radius about 1/2.
void BM_Sylvester(benchmark::State& state) {
  const ModalSystem s = modal_system(state.range(0), 1);
  const Eigen::Index m = state.range(0) / 2;
  std::mt19937 generator(7);
  std::normal_distribution<double> normal;
  Matrix B = -Matrix::Identity(m, m), C(s.A.rows(), m);
  for (auto& x : B.reshaped()) x += 0.1 * normal(generator);
  for (auto& x : C.reshaped()) x = normal(generator);
  for (auto _ : state) benchmark::DoNotOptimize(quell::lyap(s.A, B, C));
}
BENCHMARK(BM_Sylvester)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_DiscreteSylvester(benchmark::State& state) {
  const Eigen::Index n = state.range(0), m = n / 2;
  std::mt19937 generator(8);
  std::normal_distribution<double> normal;
  Matrix A(n, n), B(m, m), C(n, m);
  for (auto& x : A.reshaped()) x = normal(generator) / std::sqrt(double(4 * n));
  for (auto& x : B.reshaped()) x = normal(generator) / std::sqrt(double(4 * m));
  for (auto& x : C.reshaped()) x = normal(generator);
  for (auto _ : state) benchmark::DoNotOptimize(quell::dlyap(A, B, C));
}
BENCHMARK(BM_DiscreteSylvester)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);

// The generalized Lyapunov equation A X Eᵀ + E X Aᵀ + B Bᵀ = 0 with E = I + 0.1·randn and
// A = E·(modal A, ζ = 0.02, ω 50 .. 5e3): for X (SG03AD), and for its Cholesky factor X = Rᵀ R
// (SG03BD, Hammarling). With the thesis's ζ = 5e-5 up to 5e4 rad/s both solvers report the
// equation as nearly singular (SG03AD's separation estimate; SG03BD's residual 2.6e-8 > 1e-8).
struct GeneralizedSystem {
  Matrix A, E, B;
};

GeneralizedSystem generalized_system(Eigen::Index n) {
  const ModalSystem s = modal_system(n, 1, 0.02, 100.0);
  std::mt19937 generator(9);
  std::normal_distribution<double> normal;
  Matrix E = Matrix::Identity(n, n);
  for (auto& x : E.reshaped()) x += 0.1 * normal(generator) / std::sqrt(double(n));
  return {E * s.A, E, s.B};
}

void BM_GeneralizedLyap(benchmark::State& state) {
  const GeneralizedSystem g = generalized_system(state.range(0));
  const Matrix Q = g.B * g.B.transpose();
  for (auto _ : state) benchmark::DoNotOptimize(quell::glyap(g.A, g.E, Q));
}
BENCHMARK(BM_GeneralizedLyap)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_GeneralizedLyapchol(benchmark::State& state) {
  const GeneralizedSystem g = generalized_system(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(quell::glyapchol(g.A, g.E, g.B));
}
BENCHMARK(BM_GeneralizedLyapchol)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);

// The magnitude of a lightly damped second-order lead over four decades, fitted at each order.
void BM_MinimumPhaseFit(benchmark::State& state) {
  const Eigen::Index n = 100;
  quell::Vector w(n), magnitude(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    w(k) = std::pow(10.0, -2.0 + 4.0 * k / (n - 1));
    const std::complex<double> s(0.0, w(k));
    magnitude(k) = std::abs((s * s + 2.0 * s + 4.0) / (s * s + 0.5 * s + 1.0));
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::fit_minimum_phase(w, magnitude, static_cast<int>(state.range(0))).D);
}
BENCHMARK(BM_MinimumPhaseFit)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);

}  // namespace
