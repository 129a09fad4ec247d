// ModalModel: validated modal data (frequencies, mode rows at named DOFs).
#include "quell/modal/modal_model.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"

namespace quell {
namespace {

constexpr std::array<std::string_view, 3> kDirections = {"ux", "uy", "uz"};
constexpr std::array<std::string_view, 6> kComponents = {"ux", "uy", "uz", "rx", "ry", "rz"};

bool is_direction(std::string_view direction) {
  return std::find(kDirections.begin(), kDirections.end(), direction) != kDirections.end();
}

}  // namespace

ModalModel::ModalModel(Eigen::VectorXd omega, std::vector<std::string> dofs, Eigen::MatrixXd rows)
    : omega_(std::move(omega)), dofs_(std::move(dofs)), rows_(std::move(rows)) {
  require(rows_.rows() == Eigen::Index(dofs_.size()) && rows_.cols() == omega_.size(),
          "ModalModel: rows must be {}×{} (DOFs × modes), got {}×{}", dofs_.size(), omega_.size(),
          rows_.rows(), rows_.cols());
  require(rows_.allFinite(), "ModalModel: rows must be finite");
  for (Eigen::Index k = 0; k < omega_.size(); ++k) {
    require(std::isfinite(omega_[k]) && omega_[k] >= 0.0,
            "ModalModel: omega[{}] must be finite and >= 0, got {}", k, omega_[k]);
    if (k > 0)  // (require evaluates its message arguments: never index k − 1 at k = 0)
      require(omega_[k] >= omega_[k - 1],
              "ModalModel: omega must be ascending, got omega[{}] = {} < omega[{}] = {}", k,
              omega_[k], k - 1, omega_[k - 1]);
  }
  for (std::size_t i = 0; i < dofs_.size(); ++i) {
    require(!dofs_[i].empty(), "ModalModel: DOF name {} is empty", i);
    require(std::find(dofs_.begin(), dofs_.begin() + long(i), dofs_[i]) == dofs_.begin() + long(i),
            "ModalModel: DOF name '{}' is repeated", dofs_[i]);
  }
  rigid_ = (omega_.array() == 0.0).count();
}

Eigen::VectorXd ModalModel::frequencies_hz() const { return omega_ / (2.0 * std::numbers::pi); }

Eigen::Index ModalModel::dof_index(std::string_view dof) const {
  const auto it = std::find(dofs_.begin(), dofs_.end(), dof);
  require(it != dofs_.end(), "ModalModel: unknown DOF '{}' (valid: {})", dof,
          fmt::join(dofs_, ", "));
  return it - dofs_.begin();
}

ModalModel ModalModel::with_participation(std::string direction, Eigen::RowVectorXd gamma) const {
  require(is_direction(direction),
          "ModalModel: participation direction: expected ux, uy or uz, got '{}'", direction);
  require(gamma.size() == modes(),
          "ModalModel: participation factors of {}: expected {} (one per mode), got {}", direction,
          modes(), gamma.size());
  require(gamma.allFinite(), "ModalModel: participation factors of {} must be finite", direction);
  ModalModel copy = *this;
  copy.participation_.insert_or_assign(std::move(direction), std::move(gamma));
  return copy;
}

bool ModalModel::has_participation(std::string_view direction) const {
  return participation_.find(direction) != participation_.end();
}

const Eigen::RowVectorXd& ModalModel::participation(std::string_view direction) const {
  const auto it = participation_.find(direction);
  if (it == participation_.end()) {
    std::vector<std::string> directions;
    for (const auto& entry : participation_) directions.push_back(entry.first);
    throw InvalidArgument(fmt::format(
        "ModalModel: no participation factors for base direction '{}' (the model carries: {})",
        direction, directions.empty() ? "none" : fmt::format("{}", fmt::join(directions, ", "))));
  }
  return it->second;
}

double ModalModel::base_motion(std::string_view direction, std::string_view dof) const {
  require(is_direction(direction), "ModalModel: base direction: expected ux, uy or uz, got '{}'",
          direction);
  dof_index(dof);  // a DOF of this model
  const auto colon = dof.rfind(':');
  const std::string_view component =
      colon == std::string_view::npos ? std::string_view() : dof.substr(colon + 1);
  require(std::find(kComponents.begin(), kComponents.end(), component) != kComponents.end(),
          "ModalModel: DOF '{}': expected an address ending in a component (:ux, :uy, :uz, :rx, "
          ":ry, :rz) to tell its base motion, got none (import a table column as NAME:uy=COLUMN)",
          dof);
  return component == direction ? 1.0 : 0.0;
}

}  // namespace quell
