// RAII wrappers of FFTW 3 plans (M. Frigo and S. G. Johnson, "The design and implementation of
// FFTW3", Proc. IEEE 93(2), 2005): the buffers are allocated once by fftw_malloc (SIMD-aligned),
// the plan is made once with FFTW_ESTIMATE (no timing runs, so the same plan and the same bits
// on every run) and executed as often as needed. Private to the signal module: FFTW stays out of
// the public headers.
#pragma once

#include <fftw3.h>

#include <Eigen/Core>
#include <complex>
#include <memory>

namespace quell::detail {

// Buffers owned through fftw_malloc / fftw_free.
struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
struct FftwPlanDestroy {
  void operator()(fftw_plan p) const;
};
using FftwPlan = std::unique_ptr<std::remove_pointer_t<fftw_plan>, FftwPlanDestroy>;

// The forward real-to-complex DFT of length n: X(k) = Σ x(j) e^{−2πijk/n}, k = 0..⌊n/2⌋
// (the other bins are conj(X(n − k))). Fill input(), call execute(), read output().
class RealFftPlan {
 public:
  explicit RealFftPlan(Eigen::Index n);

  Eigen::Index size() const { return n_; }
  Eigen::Map<Eigen::VectorXd> input() { return {in_.get(), n_}; }
  Eigen::Map<const Eigen::VectorXcd> output() const { return {out_.get(), n_ / 2 + 1}; }
  void execute() { fftw_execute(plan_.get()); }

 private:
  Eigen::Index n_;
  std::unique_ptr<double, FftwFree> in_;
  std::unique_ptr<std::complex<double>, FftwFree> out_;
  FftwPlan plan_;
};

// The inverse of RealFftPlan, unnormalized: x(j) = Σ_{k=0}^{n−1} X(k) e^{+2πijk/n} over the
// Hermitian extension X(n − k) = conj(X(k)) of the half spectrum k = 0..⌊n/2⌋ (the imaginary
// parts of X(0) and, for even n, X(n/2) are ignored). FFTW's c2r overwrites its input: fill
// input() before every execute().
class InverseRealFftPlan {
 public:
  explicit InverseRealFftPlan(Eigen::Index n);

  Eigen::Map<Eigen::VectorXcd> input() { return {in_.get(), n_ / 2 + 1}; }
  Eigen::Map<const Eigen::VectorXd> output() const { return {out_.get(), n_}; }
  void execute() { fftw_execute(plan_.get()); }

 private:
  Eigen::Index n_;
  std::unique_ptr<std::complex<double>, FftwFree> in_;
  std::unique_ptr<double, FftwFree> out_;
  FftwPlan plan_;
};

// The complex DFT of length n, forward (e^{−2πijk/n}) or backward (e^{+2πijk/n}, unnormalized).
class ComplexFftPlan {
 public:
  ComplexFftPlan(Eigen::Index n, bool forward);

  Eigen::Map<Eigen::VectorXcd> input() { return {in_.get(), n_}; }
  Eigen::Map<const Eigen::VectorXcd> output() const { return {out_.get(), n_}; }
  void execute() { fftw_execute(plan_.get()); }

 private:
  Eigen::Index n_;
  std::unique_ptr<std::complex<double>, FftwFree> in_;
  std::unique_ptr<std::complex<double>, FftwFree> out_;
  FftwPlan plan_;
};

}  // namespace quell::detail
