// The minimum-phase magnitude fit of SLICOT SB10YD (complex cepstrum, Oppenheim & Schafer 1989;
// least squares; Balas et al., μ-Analysis and Synthesis Toolbox, 1998).
#include "quell/linalg/minimum_phase_fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fortran.hpp"
#include "fortran_static_state.hpp"
#include "quell/base/error.hpp"

namespace quell {

using fortran::fint;

namespace {

constexpr fint kCepstrumPoints = 2048;  // SB10YD's HNPTS

const char* sb10yd_reason(fint info) {
  switch (info) {
    case 1:
      return "the discrete-to-continuous transformation failed";
    case 2:
      return "the poles of the fit could not be found";
    case 3:
      return "the inverse system could not be found (D is close to zero)";
    case 4:
      return "the zeros of the fit could not be found";
    case 5:
      return "the state-space realization could not be found";
    default:
      return "the continuous-to-discrete transformation failed";
  }
}

}  // namespace

MinimumPhaseFit fit_minimum_phase(const Vector& w, const Vector& magnitude, int order) {
  require(order >= 0, "fit_minimum_phase: order is {} (expected ≥ 0)", order);
  require(w.size() == magnitude.size(),
          "fit_minimum_phase: {} frequencies but {} magnitudes (expected one per frequency)",
          w.size(), magnitude.size());
  require(w.size() >= std::max<Eigen::Index>(2, order + 1),
          "fit_minimum_phase: {} frequencies for order {} (expected at least {})", w.size(), order,
          std::max(2, order + 1));
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    require(std::isfinite(w(k)) && w(k) >= 0.0 && (k == 0 || w(k) > w(k - 1)),
            "fit_minimum_phase: w[{}] = {} (expected finite, ≥ 0 and ascending)", k, w(k));
    require(std::isfinite(magnitude(k)) && magnitude(k) > 0.0,
            "fit_minimum_phase: magnitude[{}] = {} (expected finite and > 0)", k, magnitude(k));
  }
  const fint discfl = 0, flag = 1, lendat = static_cast<fint>(w.size());
  fint n = order;
  const fint lda = std::max<fint>(1, n), n2 = 2 * n + 1, mn = std::min(2 * lendat, n2);
  const fint lw1 = 2 * lendat + 4 * kCepstrumPoints, lw2 = lendat + 6 * kCepstrumPoints;
  const fint lw3 =
      n > 0 ? 2 * lendat * n2 + std::max(2 * lendat, n2) + std::max(mn + 6 * n + 4, 2 * mn + 1)
            : 4 * lendat + 5;
  const fint lw4 = std::max(n * n + 5 * n, 6 * n + 1 + std::min<fint>(1, n));
  const fint ldwork = std::max({fint{2}, lw1, lw2, lw3, lw4});
  const fint lzwork = n > 0 ? lendat * (n2 + 2) : lendat;
  std::vector<double> a(static_cast<std::size_t>(lda * std::max<fint>(1, n))),
      b(static_cast<std::size_t>(std::max<fint>(1, n))),
      c(static_cast<std::size_t>(std::max<fint>(1, n))), dwork(static_cast<std::size_t>(ldwork));
  std::vector<fint> iwork(static_cast<std::size_t>(std::max<fint>(2, n2)));
  std::vector<fortran::fcomplex> zwork(static_cast<std::size_t>(lzwork));
  const Vector imaginary = Vector::Zero(w.size());
  double d = 0.0;
  const double tol = 0.0;  // SB10YD's default: 4·LENDAT·N·eps
  fint info = 0;
  {
    // SB10YD → SB10ZP → TD04AD → TB01PD → TB01UD → MB01PD, whose machine constants are SAVE'd.
    const auto lock = fortran::lock_static_state();
    fortran::clear_argument_error();
    sb10yd_(&discfl, &flag, &lendat, magnitude.data(), imaginary.data(), w.data(), &n, a.data(),
            &lda, b.data(), c.data(), &d, &tol, iwork.data(), dwork.data(), &ldwork, zwork.data(),
            &lzwork, &info);
    info = fortran::check_argument_error("SB10YD", info);
  }
  require<NumericalError>(info == 0, "fit_minimum_phase: SB10YD failed for order {} ({})", order,
                          sb10yd_reason(info));
  MinimumPhaseFit fit;
  fit.A = Eigen::Map<const Matrix>(a.data(), lda, std::max<fint>(1, n)).topLeftCorner(n, n);
  fit.B = Eigen::Map<const Vector>(b.data(), n);
  fit.C = Eigen::Map<const Vector>(c.data(), n);
  fit.D = d;
  return fit;
}

}  // namespace quell
