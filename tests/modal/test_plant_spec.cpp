// Plant specs: the grammar of plant_spec.hpp, its round trip through to_string, the checks of a
// spec list, and modal damping.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quell/base/error.hpp"
#include "quell/modal/modal_damping.hpp"
#include "quell/modal/plant_spec.hpp"

namespace quell {
namespace plant_spec_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// The message of the InvalidArgument that `f` throws (fails the test if none).
template <class F>
std::string message(F f) {
  try {
    f();
  } catch (const InvalidArgument& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InvalidArgument";
  return {};
}

// Oracle: the grammar and the examples of plant_spec.hpp.
TEST(PlantSpec, ParsesInputs) {
  const InputSpec torque = parse_input_spec("tau2=torque(link2@0:rz,link1@L:rz)");
  EXPECT_EQ(torque.name, "tau2");
  EXPECT_EQ(torque.kind, InputKind::torque_pair);
  EXPECT_EQ(torque.dofs, (std::vector<std::string>{"link2@0:rz", "link1@L:rz"}));
  EXPECT_EQ(torque.role, InputRole::control);
  const InputSpec force = parse_input_spec(" d = link1@L/6:uy : disturbance ");
  EXPECT_EQ(force.name, "d");
  EXPECT_EQ(force.kind, InputKind::force);
  EXPECT_EQ(force.dofs, std::vector<std::string>{"link1@L/6:uy"});
  EXPECT_EQ(force.role, InputRole::disturbance);
  const InputSpec base = parse_input_spec("ab=base(uy):disturbance");
  EXPECT_EQ(base.kind, InputKind::base_acceleration);
  EXPECT_EQ(base.dofs, std::vector<std::string>{"uy"});
  const InputSpec unnamed = parse_input_spec("tip:uy:control");
  EXPECT_EQ(unnamed.name, "tip:uy");  // NAME defaults to the target
  EXPECT_EQ(unnamed.dofs, std::vector<std::string>{"tip:uy"});
  EXPECT_EQ(parse_input_spec("rot_L6").dofs, std::vector<std::string>{"rot_L6"});
  // a point may be named like a keyword (the 2L2JM's point `disturbance`)
  const InputSpec point = parse_input_spec("d=disturbance:uy:disturbance");
  EXPECT_EQ(point.dofs, std::vector<std::string>{"disturbance:uy"});
  EXPECT_EQ(point.role, InputRole::disturbance);
}

// Oracle: the grammar of plant_spec.hpp (defaults: displacement, absolute; NAME = the DOF).
TEST(PlantSpec, ParsesOutputs) {
  const OutputSpec acc = parse_output_spec("tip=tip:uy:acc:relative");
  EXPECT_EQ(acc.name, "tip");
  EXPECT_EQ(acc.dof, "tip:uy");
  EXPECT_EQ(acc.quantity, OutputQuantity::acceleration);
  EXPECT_EQ(acc.frame, OutputFrame::relative);
  const OutputSpec plain = parse_output_spec("tip_disp");
  EXPECT_EQ(plain.name, "tip_disp");
  EXPECT_EQ(plain.quantity, OutputQuantity::displacement);
  EXPECT_EQ(plain.frame, OutputFrame::absolute);
  EXPECT_EQ(parse_output_spec("a:ux:vel").quantity, OutputQuantity::velocity);
  EXPECT_EQ(parse_output_spec("a:ux:rel").frame, OutputFrame::relative);
  EXPECT_EQ(parse_output_spec("a:ux:disp:abs").frame, OutputFrame::absolute);
}

// Oracle: round trip — to_string gives a text that parses to the same spec.
TEST(PlantSpec, ToStringRoundTrips) {
  for (const char* text : {"tau2=torque(link2@0:rz,link1@L:rz)", "d=link1@L/6:uy:disturbance",
                           "ab=base(uy):disturbance", "tip:uy", "torque(a:rz, b:rz)"}) {
    const InputSpec spec = parse_input_spec(text);
    const InputSpec again = parse_input_spec(to_string(spec));
    EXPECT_EQ(again.kind, spec.kind) << text;
    EXPECT_EQ(again.dofs, spec.dofs) << text;
    EXPECT_EQ(again.role, spec.role) << text;
  }
  EXPECT_EQ(to_string(parse_input_spec("tip:uy")), "tip:uy");
  for (const char* text : {"tip=tip:uy:acc:relative", "tip_disp", "v=a:ux:vel"}) {
    const OutputSpec spec = parse_output_spec(text);
    const OutputSpec again = parse_output_spec(to_string(spec));
    EXPECT_EQ(again.name, spec.name) << text;
    EXPECT_EQ(again.dof, spec.dof) << text;
    EXPECT_EQ(again.quantity, spec.quantity) << text;
    EXPECT_EQ(again.frame, spec.frame) << text;
  }
  EXPECT_EQ(to_string(parse_output_spec("tip=tip:uy:acc:relative")), "tip=tip:uy:acc:rel");
}

// Oracle: the messages of plant_spec.hpp name the text, the expected and the found.
TEST(PlantSpec, BadTextsNameTheText) {
  EXPECT_THAT(message([] { parse_input_spec("=tip:uy"); }),
              AllOf(HasSubstr("'=tip:uy'"), HasSubstr("empty name")));
  EXPECT_THAT(message([] { parse_input_spec("t=torque(a:rz)"); }),
              AllOf(HasSubstr("'t=torque(a:rz)'"), HasSubstr("two DOFs")));
  EXPECT_THAT(message([] { parse_input_spec("t=torque(a:rz,b:rz"); }), HasSubstr("')'"));
  EXPECT_THAT(message([] { parse_input_spec("b=base(rz)"); }),
              AllOf(HasSubstr("base(ux), base(uy) or base(uz)"), HasSubstr("'base(rz)'")));
  EXPECT_THAT(message([] { parse_input_spec("d=:disturbance"); }), HasSubstr("expected a target"));
  EXPECT_THAT(message([] { parse_output_spec("tip:uy:rel:acc"); }),
              AllOf(HasSubstr("'tip:uy:rel:acc'"), HasSubstr("got 'rel'")));
  EXPECT_THAT(message([] { parse_output_spec("y="); }), HasSubstr("empty"));
}

// Oracle: the rules of check_plant_specs.
TEST(PlantSpec, ChecksSpecLists) {
  const auto in = [](std::vector<std::string> texts) {
    std::vector<InputSpec> specs;
    for (const auto& t : texts) specs.push_back(parse_input_spec(t));
    return specs;
  };
  const auto out = [](std::vector<std::string> texts) {
    std::vector<OutputSpec> specs;
    for (const auto& t : texts) specs.push_back(parse_output_spec(t));
    return specs;
  };
  EXPECT_NO_THROW(check_plant_specs(in({"a=base(uy)", "f=x:uy"}), out({"r=x:uy:rel", "x:uy"})));
  EXPECT_THAT(message([&] {
                check_plant_specs(in({"a=base(uy)", "b=base(uy)"}), out({"x"}));
              }),
              AllOf(HasSubstr("b=base(uy)"), HasSubstr("one base input per direction")));
  EXPECT_THAT(message([&] {
                check_plant_specs(in({"x:uy"}), out({"y=x:uy", "y=x:ux"}));
              }),
              AllOf(HasSubstr("y=x:ux"), HasSubstr("unique name")));
  EXPECT_THAT(message([&] { check_plant_specs({}, out({"x"})); }), HasSubstr("at least one input"));
  EXPECT_THAT(message([&] { check_plant_specs(in({"x:uy"}), out({"x:uy:vel:rel"})); }),
              HasSubstr("relative output only with a base input"));
  InputSpec hand_made{.name = "t", .kind = InputKind::torque_pair, .dofs = {"a:rz"}};
  EXPECT_THAT(message([&] { check_plant_specs({hand_made}, out({"x"})); }),
              HasSubstr("expected a name and 2 DOF(s), got 1"));
}

// Oracle: closed forms 2ζω (uniform, per mode) and α + βω² (Rayleigh, Chopra 11.4).
TEST(ModalDamping, TwoZetaOmega) {
  const Eigen::Vector3d omega(0.0, 10.0, 100.0);
  EXPECT_EQ(ModalDamping::uniform(5e-5).two_zeta_omega(omega), Eigen::Vector3d(0.0, 1e-3, 1e-2));
  EXPECT_EQ(ModalDamping::per_mode(Eigen::Vector3d(0.5, 0.1, 0.0)).two_zeta_omega(omega),
            Eigen::Vector3d(0.0, 2.0, 0.0));
  EXPECT_EQ(ModalDamping::rayleigh({.alpha = 0.5, .beta = 1e-4}).two_zeta_omega(omega),
            Eigen::Vector3d(0.5, 0.51, 1.5));
  EXPECT_THAT(message([] { ModalDamping::uniform(-1.0); }), HasSubstr("got -1"));
  EXPECT_THROW(ModalDamping::uniform(std::numeric_limits<double>::quiet_NaN()), InvalidArgument);
  EXPECT_THAT(message([] { ModalDamping::per_mode(Eigen::Vector2d(0.1, -0.2)); }),
              HasSubstr("mode 2"));
  EXPECT_THAT(message([] { ModalDamping::rayleigh({.alpha = 0.0, .beta = -1.0}); }),
              HasSubstr("beta"));
  EXPECT_THAT(
      message([&] { ModalDamping::per_mode(Eigen::Vector2d(0.1, 0.2)).two_zeta_omega(omega); }),
      HasSubstr("expected 3 (one per mode), got 2"));
}

}  // namespace
}  // namespace plant_spec_test
}  // namespace quell
