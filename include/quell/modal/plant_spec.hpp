// The inputs and outputs of a structural plant, named by DOF address: forces and moments at a
// DOF, a joint torque pair, enforced base acceleration; displacement, velocity or acceleration
// outputs, absolute or relative to the base. The same specs build the modal state-space model
// (modal_state_space.hpp) and the second-order model of the Newmark reference
// (second_order_model.hpp), so both see exactly the same signals.
//
//   parse_input_spec("tau2=torque(link2@0:rz,link1@L:rz)")   // control input, pair ±τ
//   parse_input_spec("d=link1@L/6:uy:disturbance")           // force, disturbance
//   parse_input_spec("ab=base(uy):disturbance")              // enforced base acceleration
//   parse_output_spec("tip=tip:uy:acc:relative")
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace quell {

enum class InputRole { control, disturbance };
enum class InputKind {
  force,              // a force or moment at one DOF (dofs[0]); B column = mode rows there
  torque_pair,        // +τ at dofs[0], −τ at dofs[1] (the two sides of a hinge)
  base_acceleration,  // enforced base acceleration [m/s²] in direction dofs[0] (ux, uy or uz)
};

struct InputSpec {
  std::string name;  // signal name in the model (unique among the inputs)
  InputKind kind = InputKind::force;
  std::vector<std::string> dofs;  // force: 1 DOF address; torque_pair: 2; base: 1 direction
  InputRole role = InputRole::control;
};

enum class OutputQuantity { displacement, velocity, acceleration };
enum class OutputFrame {
  absolute,  // in the inertial frame: relative motion + base motion (with a base input)
  relative,  // relative to the moving base; the same as absolute when there is no base input
};

struct OutputSpec {
  std::string name;  // signal name in the model (unique among the outputs)
  std::string dof;   // DOF address
  OutputQuantity quantity = OutputQuantity::displacement;
  OutputFrame frame = OutputFrame::absolute;
};

// INPUT := [NAME "="] TARGET [":" ROLE]
// TARGET := DOF | "torque(" DOF "," DOF ")" | "base(" DIRECTION ")"
// ROLE := "control" (default) | "disturbance";  DIRECTION := ux | uy | uz.
// NAME defaults to the TARGET text. Spaces around the parts are trimmed. Throws InvalidArgument
// naming the text, what was expected and what was found.
InputSpec parse_input_spec(std::string_view text);

// OUTPUT := [NAME "="] DOF [":" QUANTITY] [":" FRAME]
// QUANTITY := "disp" (default) | "vel" | "acc";  FRAME := "abs" (default) | "absolute" | "rel" |
// "relative". DOF addresses may contain ":"; the keywords are taken from the right.
// NAME defaults to the DOF. Throws InvalidArgument as parse_input_spec.
OutputSpec parse_output_spec(std::string_view text);

// The texts back, as parse_* accept them (for messages, files and the report).
std::string to_string(const InputSpec& spec);
std::string to_string(const OutputSpec& spec);

// Checks a list of inputs and outputs together: unique names, at least one of each, at most one
// base input per direction, and frame = relative only when some input is a base acceleration
// (throws InvalidArgument naming the spec).
void check_plant_specs(const std::vector<InputSpec>& inputs,
                       const std::vector<OutputSpec>& outputs);

}  // namespace quell
