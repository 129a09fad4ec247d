// Nodal analysis of a DC resistor network (Kirchhoff's current law at each free node:
// Σ_r (v_a − v_b)/R_r = 0, i.e. G v = i with the fixed nodes' voltages moved to the right-hand
// side; Hayt, Kemmerly & Durbin, "Engineering Circuit Analysis", 8th ed., §4.1).
#include "quell/hardware/resistor_network.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>

#include "quell/base/error.hpp"

namespace quell::hardware {
namespace {

// A conductance matrix whose LU has a pivot this small relative to the largest conductance has
// a node without a path to a fixed node (exact rank deficiency, up to rounding).
constexpr double kFloatingPivot = 1e-12;

// The voltage of a fixed node, or nothing for a free one.
std::optional<double> fixed_voltage(const std::string& node, double input_v, double supply_v) {
  if (node == "input") return input_v;
  if (node == "supply") return supply_v;
  if (node == "ground") return 0.0;
  return std::nullopt;
}

std::vector<std::string> free_nodes(const ResistorNetwork& network) {
  std::vector<std::string> nodes;
  for (const Resistor& r : network.resistors)
    for (const std::string& node : {r.from, r.to})
      if (!fixed_voltage(node, 0.0, 0.0) &&
          std::find(nodes.begin(), nodes.end(), node) == nodes.end())
        nodes.push_back(node);
  return nodes;
}

Eigen::Index index_of(const std::vector<std::string>& nodes, const std::string& node) {
  return std::find(nodes.begin(), nodes.end(), node) - nodes.begin();
}

void check(const ResistorNetwork& network, const std::vector<std::string>& nodes) {
  for (const Resistor& r : network.resistors) {
    require(std::isfinite(r.ohms) && r.ohms > 0.0,
            "resistor network: {}: the resistance must be finite and > 0, found {} Ω", r.name,
            r.ohms);
    require(r.from != r.to, "resistor network: {}: connects node '{}' to itself", r.name, r.from);
    require(!r.from.empty() && !r.to.empty(), "resistor network: {}: a node name is empty", r.name);
  }
  require(std::isfinite(network.supply_v), "resistor network: supply_v must be finite, found {}",
          network.supply_v);
  require(std::find(nodes.begin(), nodes.end(), network.output) != nodes.end(),
          "resistor network: the output '{}' is not a node between resistors (input, supply and "
          "ground are fixed)",
          network.output);
}

}  // namespace

NetworkSolution solve_network(const ResistorNetwork& network, double input_v) {
  require(std::isfinite(input_v), "resistor network: the input voltage must be finite, found {}",
          input_v);
  NetworkSolution s;
  s.nodes = free_nodes(network);
  check(network, s.nodes);
  const Eigen::Index n = Eigen::Index(s.nodes.size());
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd i = Eigen::VectorXd::Zero(n);
  for (const Resistor& r : network.resistors) {
    const double g = 1.0 / r.ohms;
    const auto a = fixed_voltage(r.from, input_v, network.supply_v);
    const auto b = fixed_voltage(r.to, input_v, network.supply_v);
    const Eigen::Index ia = a ? -1 : index_of(s.nodes, r.from);
    const Eigen::Index ib = b ? -1 : index_of(s.nodes, r.to);
    if (ia >= 0) G(ia, ia) += g;
    if (ib >= 0) G(ib, ib) += g;
    if (ia >= 0 && ib >= 0) {
      G(ia, ib) -= g;
      G(ib, ia) -= g;
    }
    if (ia >= 0 && b) i[ia] += g * *b;
    if (ib >= 0 && a) i[ib] += g * *a;
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(G);
  const double largest = G.cwiseAbs().maxCoeff();
  const Eigen::Index rank = lu.setThreshold(kFloatingPivot).rank();
  require(largest > 0.0 && rank == n,
          "resistor network: {} of the {} free nodes have no path to input, supply or ground "
          "(the conductance matrix is singular)",
          n - rank, n);
  s.voltages = lu.solve(i);
  s.output_v = s.voltages[index_of(s.nodes, network.output)];
  const auto voltage = [&](const std::string& node) {
    const auto fixed = fixed_voltage(node, input_v, network.supply_v);
    return fixed ? *fixed : s.voltages[index_of(s.nodes, node)];
  };
  for (const Resistor& r : network.resistors) {
    if (r.from == "input") s.input_current_a += (input_v - voltage(r.to)) / r.ohms;
    if (r.to == "input") s.input_current_a += (input_v - voltage(r.from)) / r.ohms;
  }
  return s;
}

NetworkMap network_map(const ResistorNetwork& network) {
  const double offset = solve_network(network, 0.0).output_v;
  const double gain = solve_network(network, 1.0).output_v - offset;
  require(gain != 0.0, "resistor network: the output '{}' does not depend on the input",
          network.output);
  return {.gain = gain, .offset = offset};
}

}  // namespace quell::hardware
