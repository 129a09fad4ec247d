// The DFT and the one-sided amplitude spectrum through FFTW's real-to-complex and complex
// transforms (Frigo & Johnson, Proc. IEEE 93(2), 2005).
#include "quell/signal/fft.hpp"

#include <cmath>
#include <complex>

#include "fft_plan.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using Eigen::Index;

void check_signal(Index size, bool finite, const char* name) {
  require(size > 0, "{}: the signal is empty", name);
  require(finite, "{}: the signal holds a non-finite sample", name);
}

Eigen::VectorXcd complex_transform(const Eigen::Ref<const Eigen::VectorXcd>& x, bool forward) {
  detail::ComplexFftPlan plan(x.size(), forward);
  plan.input() = x;
  plan.execute();
  return plan.output();
}

}  // namespace

Eigen::VectorXcd fft(const Eigen::Ref<const Eigen::VectorXd>& x, Index n) {
  check_signal(x.size(), x.allFinite(), "fft");
  require(n >= 0, "fft: the length n: expected ≥ 0, got {}", n);
  if (n == 0) n = x.size();
  detail::RealFftPlan plan(n);
  const Index used = std::min(n, x.size());
  plan.input().head(used) = x.head(used);
  plan.execute();
  Eigen::VectorXcd X(n);
  X.head(n / 2 + 1) = plan.output();
  for (Index k = n / 2 + 1; k < n; ++k) X(k) = std::conj(X(n - k));
  return X;
}

Eigen::VectorXcd fft_complex(const Eigen::Ref<const Eigen::VectorXcd>& x) {
  check_signal(x.size(), x.allFinite(), "fft");
  return complex_transform(x, true);
}

Eigen::VectorXcd ifft(const Eigen::Ref<const Eigen::VectorXcd>& X) {
  check_signal(X.size(), X.allFinite(), "ifft");
  return complex_transform(X, false) / static_cast<double>(X.size());
}

Eigen::VectorXd ifft_symmetric(const Eigen::Ref<const Eigen::VectorXcd>& half, Index n) {
  require(n >= 1, "ifft: the length n: expected ≥ 1, got {}", n);
  require(half.size() == n / 2 + 1, "ifft: {} bins given for n = {}: expected {}", half.size(), n,
          n / 2 + 1);
  check_signal(half.size(), half.allFinite(), "ifft");
  detail::InverseRealFftPlan plan(n);
  plan.input() = half;
  plan.execute();
  return plan.output() / static_cast<double>(n);
}

AmplitudeSpectrum amplitude_spectrum(const Eigen::Ref<const Eigen::MatrixXd>& x, double fs) {
  require(std::isfinite(fs) && fs > 0.0, "amplitude spectrum: fs: expected > 0, got {}", fs);
  check_signal(x.size(), x.allFinite(), "amplitude spectrum");
  const Index n = x.rows(), bins = n / 2 + 1;
  detail::RealFftPlan plan(n);
  AmplitudeSpectrum result{Eigen::VectorXd::LinSpaced(bins, 0.0, static_cast<double>(bins - 1)) *
                               (fs / static_cast<double>(n)),
                           Eigen::MatrixXd(bins, x.cols())};
  // 2/N on the bins that stand for a pair ±f, 1/N on DC and on the Nyquist bin of an even N.
  Eigen::VectorXd scale = Eigen::VectorXd::Constant(bins, 2.0 / static_cast<double>(n));
  scale(0) /= 2.0;
  if (n % 2 == 0) scale(bins - 1) /= 2.0;
  for (Index j = 0; j < x.cols(); ++j) {
    plan.input() = x.col(j);
    plan.execute();
    result.amplitude.col(j) = plan.output().cwiseAbs().cwiseProduct(scale);
  }
  return result;
}

}  // namespace quell
