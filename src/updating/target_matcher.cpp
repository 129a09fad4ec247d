// Pairing of update targets with computed modes: by order, by mode number, by kind (the kinetic
// energy classification of classify_modes) or by the modal assurance criterion (Allemang and
// Brown, 1st IMAC, 1982) with the assignment of largest total MAC (pair_modes, Kuhn 1955).
#include "updating/target_matcher.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>

#include "quell/base/error.hpp"
#include "quell/modal/modal_assurance.hpp"
#include "quell/modal/mode_classification.hpp"

namespace quell::updating {
namespace {

[[noreturn]] void no_mode(std::size_t i, const FrequencyTarget& t, std::string_view why) {
  throw NumericalError(fmt::format("target {} ({} Hz): {}", i + 1, t.frequency, why));
}

}  // namespace

Eigen::Index TargetMatcher::modes_to_compute(const UpdateTargets& targets, Eigen::Index requested,
                                             Eigen::Index rigid, Eigen::Index dofs) {
  if (requested > 0) return requested;
  const auto count = Eigen::Index(targets.targets.size());
  Eigen::Index modes = rigid + count;
  if (targets.pairing == TargetPairing::mode)
    for (const FrequencyTarget& t : targets.targets) modes = std::max(modes, Eigen::Index(t.mode));
  if (targets.pairing == TargetPairing::kind || targets.pairing == TargetPairing::mac)
    modes = rigid + 2 * count + 4;
  return std::min(modes, dofs);
}

TargetMatcher::TargetMatcher(const UpdateTargets& targets, const fem::FeModel& fe,
                             Eigen::Index modes, Eigen::Index rigid)
    : targets_(targets) {
  const auto count = Eigen::Index(targets.targets.size());
  require(count > 0, "update targets: no targets");
  require(count <= modes - rigid,
          "update targets: {} targets, but only {} flexible modes are computed ({} modes, {} "
          "rigid)",
          count, modes - rigid, modes, rigid);
  for (std::size_t i = 0; i < targets.targets.size(); ++i) {
    const int mode = targets.targets[i].mode;
    if (targets.pairing != TargetPairing::mode) continue;
    require(mode > rigid && mode <= modes,
            "update targets: target {} names mode {}, outside the flexible modes computed ({} "
            "… {})",
            i + 1, mode, rigid + 1, modes);
  }
  if (targets.pairing != TargetPairing::mac) return;
  rows_.resize(Eigen::Index(targets.dofs.size()), fe.dofs.size());
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t d = 0; d < targets.dofs.size(); ++d) {
    const Eigen::SparseVector<double> f = fe.dofs.functional(targets.dofs[d]);
    for (Eigen::SparseVector<double>::InnerIterator it(f); it; ++it)
      entries.emplace_back(int(d), int(it.index()), it.value());
  }
  rows_.setFromTriplets(entries.begin(), entries.end());
  shapes_.resize(Eigen::Index(targets.dofs.size()), count);
  for (Eigen::Index i = 0; i < count; ++i) shapes_.col(i) = targets.targets[std::size_t(i)].shape;
}

TargetPairs TargetMatcher::pair(const fem::FeModel& fe, const ModalSolution& solution) const {
  const std::vector<FrequencyTarget>& targets = targets_.targets;
  const auto rigid = int(solution.rigid_modes);
  const auto modes = int(solution.omega.size());
  TargetPairs pairs{std::vector<int>(targets.size(), -1),
                    std::vector<std::optional<double>>(targets.size())};
  switch (targets_.pairing) {
    case TargetPairing::order:
      for (std::size_t i = 0; i < targets.size(); ++i) pairs.modes[i] = rigid + int(i);
      break;
    case TargetPairing::mode:
      for (std::size_t i = 0; i < targets.size(); ++i) pairs.modes[i] = targets[i].mode - 1;
      break;
    case TargetPairing::kind: {
      const std::vector<ModeClass> classes =
          classify_modes(fe, solution, vertical_axis(fe.dimension));
      std::map<std::string_view, int> from;  // per kind (or part): the next mode to take
      for (std::size_t i = 0; i < targets.size(); ++i) {
        const std::string_view kind = target_kind_name(targets[i]);
        int& k = from.try_emplace(kind, rigid).first->second;
        while (k < modes && mode_kind_name(classes[std::size_t(k)]) != kind) ++k;
        if (k == modes)
          no_mode(i, targets[i],
                  fmt::format("fewer {} modes among the {} computed than targets of that kind",
                              kind, modes));
        pairs.modes[i] = k++;
      }
      break;
    }
    case TargetPairing::mac: {
      const Matrix computed = rows_ * solution.Z.rightCols(modes - rigid);
      // A mode that does not move the measured DOFs has MAC 0 with every shape.
      std::vector<int> moving;
      for (int j = 0; j < computed.cols(); ++j)
        if (computed.col(j).squaredNorm() > 0.0) moving.push_back(j);
      Matrix moved(computed.rows(), Eigen::Index(moving.size()));
      for (std::size_t j = 0; j < moving.size(); ++j)
        moved.col(Eigen::Index(j)) = computed.col(moving[j]);
      if (moving.empty()) no_mode(0, targets[0], "no computed mode moves the target DOFs");
      const Matrix mac = modal_assurance(shapes_, moved);
      const std::vector<int> paired = pair_modes(mac, targets_.mac_threshold);
      for (std::size_t i = 0; i < targets.size(); ++i) {
        if (paired[i] < 0) {
          Eigen::Index best = 0;
          const double largest = mac.row(Eigen::Index(i)).maxCoeff(&best);
          no_mode(
              i, targets[i],
              fmt::format("no computed mode has MAC >= {} with its shape (best: mode {}, "
                          "MAC {:.3g})",
                          targets_.mac_threshold, rigid + moving[std::size_t(best)] + 1, largest));
        }
        pairs.modes[i] = rigid + moving[std::size_t(paired[i])];
        pairs.mac[i] = mac(Eigen::Index(i), paired[i]);
      }
      break;
    }
  }
  return pairs;
}

}  // namespace quell::updating
