// Newmark's method (N. M. Newmark, "A method of computation for structural dynamics", J. Eng.
// Mech. Div. ASCE 85, 1959) in the effective-stiffness form of Bathe, "Finite Element
// Procedures", 2nd ed., Table 9.3, with ANSYS's parameters β = ¼(1+γ)², δ = ½+γ.
#include "quell/simulation/newmark.hpp"

#include <Eigen/SparseCholesky>
#include <cmath>

#include "quell/base/error.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;
using SparseLdlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;

constexpr double kNewmarkGridRtol = 1e-6;  // as lsim: the grid must be uniform to this

double uniform_step(const TimeSeries& u) {
  require(u.samples() >= 2, "newmark: the input has {} sample, expected at least 2", u.samples());
  const double h = u.sample_time();
  for (Index k = 1; k < u.samples(); ++k) {
    const double dt = u.t()(k) - u.t()(k - 1);
    require(std::abs(dt - h) <= kNewmarkGridRtol * h,
            "newmark: the input's time grid must be uniform with step {} (to {} relative), but "
            "t({}) − t({}) = {}",
            h, kNewmarkGridRtol, k + 1, k, dt);
  }
  return h;
}

Vector initial_or_zero(const Vector& v, Index n, const char* name) {
  require(v.size() == 0 || v.size() == n, "newmark: {} must have {} entries or none, got {}", name,
          n, v.size());
  return v.size() == 0 ? Vector::Zero(n) : v;
}

void factor(SparseLdlt& ldlt, const Eigen::SparseMatrix<double>& matrix, const char* name) {
  ldlt.compute(matrix);
  require<NumericalError>(ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() > 0.0,
                          "newmark: the {} is not positive definite", name);
}

// The Newmark state (q, q̇, q̈) and its update by one step of length h.
class Integrator {
 public:
  Integrator(const SecondOrderSystem& s, double h, double gamma)
      : s_(s), beta_(0.25 * (1 + gamma) * (1 + gamma)), delta_(0.5 + gamma), h_(h) {
    factor(effective_, s.K + s.M / (beta_ * h * h) + (delta_ / (beta_ * h)) * s.C,
           "effective stiffness K + M/(βΔt²) + δC/(βΔt)");
  }

  void start(Vector q, Vector v, const Vector& f0) {
    q_ = std::move(q);
    v_ = std::move(v);
    SparseLdlt mass;
    factor(mass, s_.M, "mass matrix M");
    a_ = mass.solve(f0 - s_.C * v_ - s_.K * q_);
  }

  // One step to the load f1; the work vectors are members so a step does not allocate.
  void step(const Vector& f1) {
    const double b = beta_, d = delta_, h = h_;
    mq_.noalias() = q_ / (b * h * h) + v_ / (b * h) + (0.5 / b - 1) * a_;
    cq_.noalias() = (d / (b * h)) * q_ + (d / b - 1) * v_ + (h / 2 * (d / b - 2)) * a_;
    rhs_ = f1;
    rhs_.noalias() += s_.M * mq_;
    rhs_.noalias() += s_.C * cq_;
    q1_ = effective_.solve(rhs_);
    a1_.noalias() = (q1_ - q_) / (b * h * h) - v_ / (b * h) - (0.5 / b - 1) * a_;
    v_ += h * ((1 - d) * a_ + d * a1_);
    q_.swap(q1_);
    a_.swap(a1_);
  }

  Vector output() const { return s_.Cd * q_ + s_.Cv * v_ + s_.Ca * a_; }

 private:
  const SecondOrderSystem& s_;
  double beta_, delta_, h_;
  SparseLdlt effective_;
  Vector q_, v_, a_;
  Vector mq_, cq_, rhs_, q1_, a1_;  // work vectors of step()
};

// Base displacement and velocity: the exact double and single integrals of the piecewise-linear
// input, from rest.
struct BaseMotion {
  Vector x, v;
  void step(const Vector& u0, const Vector& u1, double h) {
    x += h * v + (h * h / 6) * (2 * u0 + u1);
    v += (h / 2) * (u0 + u1);
  }
};

}  // namespace

TimeSeries newmark(const SecondOrderSystem& system, const TimeSeries& u,
                   const NewmarkOptions& options) {
  check(system);
  require(u.channels() == system.nu(),
          "newmark: the input has {} channels, expected one per model input ({})", u.channels(),
          system.nu());
  require(std::isfinite(options.gamma) && options.gamma >= 0.0,
          "newmark: gamma must be finite and ≥ 0, got {}", options.gamma);
  const double h = uniform_step(u);
  const Index N = u.samples(), n = system.n();
  const Matrix& U = u.values();

  Integrator integrator(system, h, options.gamma);
  integrator.start(initial_or_zero(options.q0, n, "q0"), initial_or_zero(options.v0, n, "v0"),
                   system.F * U.row(0).transpose());
  BaseMotion base{Vector::Zero(system.nu()), Vector::Zero(system.nu())};
  const bool has_base = system.base_displacement.any() || system.base_velocity.any();

  Matrix y(N, system.ny());
  const Index report_every = std::max<Index>(1, N / 100);
  for (Index k = 0;; ++k) {
    const Vector uk = U.row(k).transpose();
    y.row(k) = (integrator.output() + system.base_displacement * base.x +
                system.base_velocity * base.v + system.base_acceleration * uk)
                   .transpose();
    require<NumericalError>(y.row(k).allFinite(),
                            "newmark: the response overflowed at t = {} (sample {})", u.t()(k),
                            k + 1);
    if (options.progress && (k % report_every == 0 || k == N - 1))
      options.progress(static_cast<double>(k + 1) / static_cast<double>(N));
    if (k == N - 1) break;
    const Vector u1 = U.row(k + 1).transpose();
    integrator.step(system.F * u1);
    if (has_base) base.step(uk, u1, h);
  }
  return TimeSeries(u.t(), std::move(y), system.output_names);
}

}  // namespace quell
