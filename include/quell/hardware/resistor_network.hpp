// A DC resistor network solved by nodal analysis (Kirchhoff's current law at every free node,
// G v = i; e.g. Hayt, Kemmerly & Durbin, "Engineering Circuit Analysis", 8th ed., ch. 4): the
// level shifter of thesis Fig. 5.2 that maps the charge amplifier's −5…+5 V into the ADC's
// 0…5 V. Three nodes are fixed: "input" (the driving voltage), "supply" (supply_v) and "ground"
// (0 V); every other node named by a resistor is free; `output` is the node the ADC reads.
//
//   const ResistorNetwork net{.supply_v = 5, .output = "adc", .resistors = {
//       {"R1", 50e3, "input", "adc"}, {"R2", 3e6, "adc", "ground"}, {"R3", 50e3, "supply",
//       "adc"}}};
//   const NetworkMap map = network_map(net);   // v_adc = map.gain · v_in + map.offset
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace quell::hardware {

struct Resistor {
  std::string name;
  double ohms = 0.0;  // > 0, finite
  std::string from, to;
};

struct ResistorNetwork {
  double supply_v = 0.0;
  std::string output;  // a free node
  std::vector<Resistor> resistors;
};

struct NetworkSolution {
  std::vector<std::string> nodes;  // the free nodes, in order of first appearance
  Eigen::VectorXd voltages;        // V, one per free node
  double output_v = 0.0;
  double input_current_a = 0.0;  // drawn from the input source (positive into the network)
};

// The node voltages for an input voltage. Throws InvalidArgument for a resistance that is not
// finite and > 0, a resistor between a node and itself, an output that is not a free node, or a
// free node with no path to a fixed one (the conductance matrix is singular): naming it.
NetworkSolution solve_network(const ResistorNetwork& network, double input_v);

// The network is linear, so the output is affine in the input: v_out = gain · v_in + offset
// (two solves, at v_in = 0 and 1). Throws as solve_network, and if gain = 0 (the output does not
// depend on the input).
struct NetworkMap {
  double gain = 0.0;
  double offset = 0.0;  // V
};
NetworkMap network_map(const ResistorNetwork& network);

}  // namespace quell::hardware
