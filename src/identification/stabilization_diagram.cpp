// Stabilization diagram and the selection of the physical modes (Peeters & De Roeck, J. Dyn.
// Sys. Meas. Control 123, 2001, §5): n4sid at each order (one compression of the data) or the
// eigensystem realization at each order (one SVD of the Hankel matrix), each pole
// compared with the nearest pole (in frequency) of the previous order; the stable poles grouped by
// frequency over the orders, a group stable at most orders a physical mode.
#include "quell/identification/stabilization_diagram.hpp"

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/identification/era.hpp"
#include "quell/modal/modal_assurance.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

bool within(double value, double reference, double tol) {
  return std::abs(value - reference) <= tol * std::abs(reference);
}

// The poles of `modes` classified against `previous` (none stable without a predecessor).
std::vector<StabilizationPole> classify(const std::vector<IdentifiedMode>& modes,
                                        const std::vector<IdentifiedMode>& previous,
                                        const StabilizationCriteria& criteria) {
  std::vector<StabilizationPole> poles;
  for (const IdentifiedMode& mode : modes) {
    StabilizationPole pole{mode};
    const auto nearest = std::min_element(
        previous.begin(), previous.end(), [&](const IdentifiedMode& a, const IdentifiedMode& b) {
          return std::abs(a.frequency - mode.frequency) < std::abs(b.frequency - mode.frequency);
        });
    if (nearest != previous.end()) {
      pole.stable_frequency = within(mode.frequency, nearest->frequency, criteria.frequency_tol);
      pole.stable_damping = within(mode.damping, nearest->damping, criteria.damping_tol);
      pole.stable_shape = mode.shape.norm() > 0.0 && nearest->shape.norm() > 0.0 &&
                          modal_assurance(ComplexMatrix(mode.shape), ComplexMatrix(nearest->shape))(
                              0, 0) >= criteria.mac;
    }
    poles.push_back(std::move(pole));
  }
  return poles;
}

// The stable decaying poles grouped by frequency (a group follows its latest member), each
// group that is stable at more than the fraction of the compared orders a selected mode.
std::vector<SelectedMode> select_modes(const std::vector<StabilizationOrder>& orders,
                                       const StabilizationCriteria& criteria) {
  std::vector<std::vector<IdentifiedMode>> groups;
  for (const StabilizationOrder& order : orders) {
    std::vector<bool> grown(groups.size(), false);
    for (const StabilizationPole& pole : order.poles) {
      if (!pole.stable() || pole.mode.damping <= 0.0) continue;
      auto group = groups.begin();
      for (; group != groups.end(); ++group)
        if (!grown[std::size_t(group - groups.begin())] &&
            within(pole.mode.frequency, group->back().frequency, criteria.frequency_tol))
          break;
      if (group == groups.end()) {
        groups.push_back({pole.mode});
        grown.push_back(true);
      } else {
        group->push_back(pole.mode);
        grown[std::size_t(group - groups.begin())] = true;
      }
    }
  }
  const double compared = double(orders.size() - 1);
  std::vector<SelectedMode> selected;
  for (std::vector<IdentifiedMode>& group : groups) {
    if (double(group.size()) <= criteria.selection_fraction * compared) continue;
    const auto median = group.begin() + std::ptrdiff_t(group.size() / 2);
    std::nth_element(
        group.begin(), median, group.end(),
        [](const IdentifiedMode& a, const IdentifiedMode& b) { return a.frequency < b.frequency; });
    selected.push_back({*median, Index(group.size())});
  }
  std::sort(selected.begin(), selected.end(), [](const SelectedMode& a, const SelectedMode& b) {
    return a.mode.frequency < b.mode.frequency;
  });
  return selected;
}

// The poles of `model` (of `order` states) classified against those of the previous order,
// which become these.
StabilizationOrder next_order(Index order, const StateSpace& model,
                              std::vector<IdentifiedMode>& previous,
                              const StabilizationCriteria& criteria) {
  std::vector<IdentifiedMode> modes = modal_parameters(model);
  StabilizationOrder classified{order, classify(modes, previous, criteria)};
  previous = std::move(modes);
  return classified;
}

void require_orders(Index min_order, Index max_order) {
  require(min_order >= 1 && min_order < max_order,
          "stabilization_diagram: expected orders 1 <= min < max, got {}..{}", min_order,
          max_order);
}

void require_criteria(const StabilizationCriteria& c) {
  for (const auto& [name, value] :
       {std::pair{"frequency_tol", c.frequency_tol}, std::pair{"damping_tol", c.damping_tol},
        std::pair{"mac", c.mac}, std::pair{"selection_fraction", c.selection_fraction}})
    require(value > 0.0 && value <= 1.0,
            "stabilization_diagram: criterion {} must be in (0, 1], got {}", name, value);
}

}  // namespace

StabilizationDiagram stabilization_diagram(const Matrix& u, const Matrix& y, double Ts,
                                           Index min_order, Index max_order,
                                           const N4sidOptions& options,
                                           const StabilizationCriteria& criteria) {
  return stabilization_diagram(std::span<const Matrix>(&u, 1), std::span<const Matrix>(&y, 1), Ts,
                               min_order, max_order, options, criteria);
}

StabilizationDiagram stabilization_diagram(std::span<const Matrix> u, std::span<const Matrix> y,
                                           double Ts, Index min_order, Index max_order,
                                           const N4sidOptions& options,
                                           const StabilizationCriteria& criteria) {
  require_orders(min_order, max_order);
  require_criteria(criteria);
  StabilizationDiagram diagram;
  std::vector<IdentifiedMode> previous;
  for (const IdentifiedModel& identified : n4sid_orders(u, y, Ts, min_order, max_order, options))
    diagram.orders.push_back(next_order(identified.order, identified.model, previous, criteria));
  Index samples = 0;
  for (const Matrix& record : y) samples += record.rows();
  diagram.block_rows = n4sid_block_rows(
      {.method = options.method, .order = max_order, .block_rows = options.block_rows}, samples,
      u[0].cols(), y[0].cols());
  diagram.selected = select_modes(diagram.orders, criteria);
  return diagram;
}

StabilizationDiagram era_stabilization_diagram(const std::vector<Matrix>& markov, double Ts,
                                               Index min_order, Index max_order, Index rows,
                                               const StabilizationCriteria& criteria) {
  require_orders(min_order, max_order);
  require_criteria(criteria);
  StabilizationDiagram diagram;
  std::vector<IdentifiedMode> previous;
  for (const EraResult& realized : era_orders(markov, Ts, min_order, max_order, rows)) {
    diagram.orders.push_back(next_order(realized.order, realized.model, previous, criteria));
    diagram.block_rows = realized.rows;
  }
  diagram.selected = select_modes(diagram.orders, criteria);
  return diagram;
}

}  // namespace quell
