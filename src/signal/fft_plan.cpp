// FFTW plan ownership (Frigo & Johnson, Proc. IEEE 93(2), 2005). FFTW's planner is not
// thread-safe (FFTW manual, section 5.4 "Thread safety"): making and destroying plans is
// serialized by one mutex; executing a plan on its own buffers is safe from any thread.
#include "fft_plan.hpp"

#include <cstdint>
#include <mutex>
#include <new>

#include "quell/base/error.hpp"

namespace quell::detail {
namespace {

std::mutex& planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

template <class T>
std::unique_ptr<T, FftwFree> allocate(Eigen::Index n) {
  void* p = fftw_malloc(sizeof(T) * static_cast<std::size_t>(n));
  if (p == nullptr) throw std::bad_alloc();
  return std::unique_ptr<T, FftwFree>(static_cast<T*>(p));
}

fftw_complex* as_fftw(std::complex<double>* p) {
  // std::complex<double> and fftw_complex (double[2]) share their layout (FFTW manual 4.1.1).
  return reinterpret_cast<fftw_complex*>(p);
}

Eigen::Index valid_length(Eigen::Index n) {
  require(n >= 1 && n <= INT32_MAX, "FFT length: expected 1..2³¹−1, got {}", n);
  return n;
}

FftwPlan checked(fftw_plan plan, Eigen::Index n) {
  require<NumericalError>(plan != nullptr, "FFTW could not make a plan of length {}", n);
  return FftwPlan(plan);
}

}  // namespace

void FftwPlanDestroy::operator()(fftw_plan p) const {
  const std::lock_guard lock(planner_mutex());
  fftw_destroy_plan(p);
}

RealFftPlan::RealFftPlan(Eigen::Index n)
    : n_(valid_length(n)),
      in_(allocate<double>(n_)),
      out_(allocate<std::complex<double>>(n_ / 2 + 1)) {
  input().setZero();
  const std::lock_guard lock(planner_mutex());
  plan_ = checked(
      fftw_plan_dft_r2c_1d(static_cast<int>(n), in_.get(), as_fftw(out_.get()), FFTW_ESTIMATE), n);
}

InverseRealFftPlan::InverseRealFftPlan(Eigen::Index n)
    : n_(valid_length(n)),
      in_(allocate<std::complex<double>>(n_ / 2 + 1)),
      out_(allocate<double>(n_)) {
  input().setZero();
  const std::lock_guard lock(planner_mutex());
  plan_ = checked(
      fftw_plan_dft_c2r_1d(static_cast<int>(n), as_fftw(in_.get()), out_.get(), FFTW_ESTIMATE), n);
}

ComplexFftPlan::ComplexFftPlan(Eigen::Index n, bool forward)
    : n_(valid_length(n)),
      in_(allocate<std::complex<double>>(n_)),
      out_(allocate<std::complex<double>>(n_)) {
  input().setZero();
  const std::lock_guard lock(planner_mutex());
  plan_ = checked(fftw_plan_dft_1d(static_cast<int>(n), as_fftw(in_.get()), as_fftw(out_.get()),
                                   forward ? FFTW_FORWARD : FFTW_BACKWARD, FFTW_ESTIMATE),
                  n);
}

}  // namespace quell::detail
