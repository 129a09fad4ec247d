// Modal damping: uniform ζ, ζ per mode, or Rayleigh C = αM + βK giving 2ζᵢωᵢ = α + βωᵢ²
// (Chopra, Dynamics of Structures, 4th ed., section 11.4.1).
#include "quell/modal/modal_damping.hpp"

#include <cmath>

#include "quell/base/error.hpp"

namespace quell {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// C++20 deduces it without the guide (P1816); Debian's clang 14 (the fuzz preset) does not.
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

void check_ratio(double zeta, std::string_view what) {
  require(std::isfinite(zeta) && zeta >= 0.0, "ModalDamping: {}: expected a finite ζ >= 0, got {}",
          what, zeta);
}

}  // namespace

ModalDamping ModalDamping::uniform(double zeta) {
  check_ratio(zeta, "uniform ratio");
  ModalDamping damping;
  damping.value_ = zeta;
  return damping;
}

ModalDamping ModalDamping::per_mode(Eigen::VectorXd zeta) {
  for (Eigen::Index k = 0; k < zeta.size(); ++k)
    check_ratio(zeta[k], fmt::format("ratio of mode {}", k + 1));
  ModalDamping damping;
  damping.value_ = std::move(zeta);
  return damping;
}

ModalDamping ModalDamping::rayleigh(RayleighDamping coefficients) {
  require(std::isfinite(coefficients.alpha) && coefficients.alpha >= 0.0,
          "ModalDamping: Rayleigh alpha: expected a finite value >= 0, got {}", coefficients.alpha);
  require(std::isfinite(coefficients.beta) && coefficients.beta >= 0.0,
          "ModalDamping: Rayleigh beta: expected a finite value >= 0, got {}", coefficients.beta);
  ModalDamping damping;
  damping.value_ = coefficients;
  return damping;
}

Eigen::VectorXd ModalDamping::two_zeta_omega(const Eigen::VectorXd& omega) const {
  return std::visit(Overloaded{
                        [&](double zeta) -> Eigen::VectorXd { return 2.0 * zeta * omega; },
                        [&](const Eigen::VectorXd& zeta) -> Eigen::VectorXd {
                          require(
                              zeta.size() == omega.size(),
                              "ModalDamping: per-mode ratios: expected {} (one per mode), got {}",
                              omega.size(), zeta.size());
                          return 2.0 * zeta.cwiseProduct(omega);
                        },
                        [&](const RayleighDamping& c) -> Eigen::VectorXd {
                          return (c.alpha + c.beta * omega.array().square()).matrix();
                        },
                    },
                    value_);
}

}  // namespace quell
