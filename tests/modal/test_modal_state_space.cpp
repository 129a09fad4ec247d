// The modal state-space model (thesis eqs. 3-32 to 3-35): the thesis's full-order models of
// Appendices K, L, M rebuilt from the example modal tables, closed-form transfer functions of
// one mode, base excitation, and the messages of bad specs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "lti/transfer_function.hpp"
#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/io/model_file.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/spec_lists.hpp"
#include "quell_test/thesis_models.hpp"

namespace quell {
namespace {

using ::testing::AllOf;
using testing::example;
using ::testing::HasSubstr;

constexpr double kThesisZeta = 5e-5;  // thesis section 3.3
// The JSON model was generated from the CSV by the same arithmetic (ω², 2ζω, copies of the
// rows): the only differences are the last bit of a product.
constexpr double kSameArithmetic = 1e-15;
// Closed-form transfer functions against a dense LU solve of (sI − A): a few ulps times the
// condition of sI − A near a lightly damped resonance (ζ = 0.01 here).
constexpr double kClosedForm = 1e-12;

using testing::inputs;
using testing::outputs;

// A printed thesis entry: the value and half a unit of its last printed digit.
struct Printed {
  double value;
  double half_unit;
};

// The A block of mode k (1-based) against the thesis's printed −ω² and −2ζω.
void expect_block(const StateSpace& sys, int k, Printed minus_w2, Printed minus_damping) {
  const Eigen::Index q = 2 * (k - 1);
  EXPECT_EQ(sys.A()(q, q), 0.0) << "mode " << k;
  EXPECT_EQ(sys.A()(q, q + 1), 1.0) << "mode " << k;
  EXPECT_NEAR(sys.A()(q + 1, q), minus_w2.value, minus_w2.half_unit) << "mode " << k;
  EXPECT_NEAR(sys.A()(q + 1, q + 1), minus_damping.value, minus_damping.half_unit) << "mode " << k;
}

// B rows (velocity states) and C entries (displacement states) of mode k (1-based), two decimals.
void expect_rows(const StateSpace& sys, int k, const std::vector<double>& b, double c) {
  const Eigen::Index q = 2 * (k - 1);
  for (std::size_t j = 0; j < b.size(); ++j) {
    EXPECT_EQ(sys.B()(q, Eigen::Index(j)), 0.0) << "mode " << k;
    EXPECT_NEAR(sys.B()(q + 1, Eigen::Index(j)), b[j], 0.005) << "mode " << k << " input " << j;
  }
  EXPECT_NEAR(sys.C()(0, q), c, 0.005) << "mode " << k;
  EXPECT_EQ(sys.C()(0, q + 1), 0.0) << "mode " << k;
}

constexpr double kDamp = 0.005;  // the damping entries are printed with two decimals

// Oracle: examples/cantilever/cantilever.json, the Appendix K model generated from the CSV by
// the rule of eqs. 3-32 to 3-35 (read_model).
TEST(ModalStateSpace, CantileverCsvGivesTheShippedAppendixKModel) {
  const ModalModel modes = read_modal_table(example("cantilever/cantilever_modes.csv"));
  const ModalPlant plant = modal_state_space(modes, inputs({"u=rot_L6"}), outputs({"y=tip_disp"}),
                                             ModalDamping::uniform(kThesisZeta));
  const StateSpace reference = read_model(example("cantilever/cantilever.json"));
  EXPECT_TRUE(testing::matrices_near(plant.sys.A(), reference.A(), kSameArithmetic));
  EXPECT_TRUE(testing::matrices_near(plant.sys.B(), reference.B(), kSameArithmetic));
  EXPECT_TRUE(testing::matrices_near(plant.sys.C(), reference.C(), kSameArithmetic));
  EXPECT_TRUE(testing::matrices_near(plant.sys.D(), reference.D(), kSameArithmetic));
  EXPECT_EQ(plant.sys.state_names()[0], "q1");
  EXPECT_EQ(plant.sys.state_names()[39], "q20_dot");
  EXPECT_EQ(plant.sys.input_group("control"), std::vector<Eigen::Index>{0});
  EXPECT_TRUE(plant.sys.input_group("disturbance").empty());
}

// Oracle: thesis Appendix K as printed (A blocks of modes 1-6 and 19-20, B and C entries; the B
// entries of modes 19, 20 as Table J.1 prints them, see examples/cantilever/README.md).
TEST(ModalStateSpace, RebuildsAppendixK) {
  const ModalModel modes = read_modal_table(example("cantilever/cantilever_modes.csv"));
  const StateSpace sys = modal_state_space(modes, inputs({"rot_L6"}), outputs({"tip_disp"}),
                                           ModalDamping::uniform(kThesisZeta))
                             .sys;
  ASSERT_EQ(sys.nx(), 40);
  expect_block(sys, 1, {-2624, 0.5}, {-0.01, kDamp});
  expect_block(sys, 2, {-102969, 0.5}, {-0.03, kDamp});
  expect_block(sys, 3, {-806052, 0.5}, {-0.09, kDamp});
  expect_block(sys, 4, {-3088479, 0.5}, {-0.18, kDamp});
  expect_block(sys, 5, {-8415856, 0.5}, {-0.29, kDamp});
  expect_block(sys, 6, {-18715130, 0.5}, {-0.43, kDamp});
  expect_block(sys, 19, {-2.2e9, 0.05e9}, {-4.69, kDamp});
  expect_block(sys, 20, {-2.7e9, 0.05e9}, {-5.19, kDamp});
  const std::vector<std::pair<int, std::vector<double>>> b = {
      {1, {1.19}},  {2, {-5.04}}, {3, {8.34}},    {4, {-6.23}},
      {5, {-2.57}}, {6, {16.14}}, {19, {-82.01}}, {20, {86.73}}};
  const std::vector<double> c = {2.26, 2.26, 2.26, 2.25, 2.25, 2.25, 2.19, 2.18};
  for (std::size_t i = 0; i < b.size(); ++i) expect_rows(sys, b[i].first, b[i].second, c[i]);
}

// Oracle: thesis Appendix L as printed (inputs: joint-1 torque, disturbance force at L/6,
// joint-2 torque; output: the tip).
TEST(ModalStateSpace, RebuildsAppendixL) {
  const ModalPlant plant = modal_state_space(
      testing::appendix_l_modes(), inputs({"hinge_rot", "L6_disp:disturbance", "middle_rot"}),
      outputs({"tip_disp"}), ModalDamping::uniform(kThesisZeta));
  const StateSpace& sys = plant.sys;
  ASSERT_EQ(sys.nx(), 40);
  EXPECT_EQ(plant.rigid_modes, 1);  // ω₂ = 1 rad/s as printed
  expect_block(sys, 1, {0, 0.5}, {0, kDamp});
  expect_block(sys, 2, {-1, 0.5}, {0, kDamp});
  expect_block(sys, 3, {-28137, 0.5}, {-0.02, kDamp});
  expect_block(sys, 4, {-84213, 0.5}, {-0.03, kDamp});
  expect_block(sys, 5, {-389135, 0.5}, {-0.06, kDamp});
  expect_block(sys, 6, {-703910, 0.5}, {-0.08, kDamp});
  expect_block(sys, 19, {-1.4e8, 0.05e8}, {-1.17, kDamp});
  expect_block(sys, 20, {-1.6e8, 0.05e8}, {-1.26, kDamp});
  const std::vector<std::pair<int, std::vector<double>>> b = {
      {1, {0.69, 0.22, 0.69}},     {2, {-1.31, -0.42, 2.87}}, {3, {-4.77, -1.24, 0.84}},
      {4, {3.19, 0.69, 8.48}},     {5, {9.27, 1.21, 1.76}},   {6, {-5.57, -0.47, 14.69}},
      {19, {-39.55, -0.24, 7.35}}, {20, {21.2, -0.12, 56.23}}};
  const std::vector<double> c = {1.38, 1.57, -1.01, -2.01, 1.04, 2.0, -1.03, -1.99};
  for (std::size_t i = 0; i < b.size(); ++i) expect_rows(sys, b[i].first, b[i].second, c[i]);
  EXPECT_EQ(sys.input_group("control"), (std::vector<Eigen::Index>{0, 2}));
  EXPECT_EQ(sys.input_group("disturbance"), std::vector<Eigen::Index>{1});
}

// Oracle: thesis Appendix M as printed (inputs: base force dof1, joint moments dof6, dof7;
// output: the end effector dof3).
TEST(ModalStateSpace, RebuildsAppendixM) {
  const ModalModel modes = read_modal_table(example("five_dof/fivedof_modes.csv"));
  const ModalPlant plant =
      modal_state_space(modes, inputs({"d=dof1:disturbance", "m2=dof6", "m3=dof7"}),
                        outputs({"tip=dof3"}), ModalDamping::uniform(kThesisZeta));
  const StateSpace& sys = plant.sys;
  ASSERT_EQ(sys.nx(), 60);
  EXPECT_EQ(plant.rigid_modes, 1);  // mode 2 has ω² = 0.63, mode 4 ω² = 3521.79
  expect_block(sys, 1, {0, 0.005}, {0, kDamp});
  expect_block(sys, 2, {-0.63, 0.005}, {0, kDamp});
  expect_block(sys, 3, {-2722.88, 0.005}, {-0.01, kDamp});
  expect_block(sys, 4, {-3521.79, 0.005}, {-0.01, kDamp});
  expect_block(sys, 5, {-19119.7, 0.05}, {-0.01, kDamp});
  expect_block(sys, 6, {-24015.2, 0.05}, {-0.02, kDamp});
  expect_block(sys, 29, {-2464836, 0.5}, {-0.16, kDamp});
  expect_block(sys, 30, {-2478665, 0.5}, {-0.16, kDamp});
  const std::vector<std::pair<int, std::vector<double>>> b = {
      {1, {0.11, 0, 0}},         {2, {-0.06, 0, 0.31}},  {3, {0, 0.01, 0.01}},
      {4, {-0.01, -0.37, 0.15}}, {5, {0, -0.1, 0}},      {6, {-0.01, -0.88, -0.04}},
      {29, {0, -0.76, -0.05}},   {30, {0, -0.48, -0.07}}};
  const std::vector<double> c = {0.11, 0.24, -0.01, -0.52, -0.01, 0.22, 0.21, 0.06};
  for (std::size_t i = 0; i < b.size(); ++i) expect_rows(sys, b[i].first, b[i].second, c[i]);
  EXPECT_EQ(sys.input_names(), (std::vector<std::string>{"d", "m2", "m3"}));
  EXPECT_EQ(sys.input_group("disturbance"), std::vector<Eigen::Index>{0});
}

// One mode ω with rows φ at two DOFs; ζ = 0.01.
constexpr double kOmega = 30.0, kZeta = 0.01;
ModalModel one_mode() {
  Eigen::MatrixXd rows(3, 1);
  rows << 0.7, -1.3, 0.4;  // a:uy, b:rz, c:rz
  return ModalModel(Eigen::VectorXd::Constant(1, kOmega), {"a:uy", "b:rz", "c:rz"}, rows);
}

// Oracle: closed form of one mode, H(s) = sᵏ φ_out b / (s² + 2ζωs + ω²), k = 0, 1, 2 for
// displacement, velocity and acceleration, b = φ_in (force) or φ_b − φ_c (torque pair).
TEST(ModalStateSpace, OneModeTransferFunctions) {
  const ModalPlant plant = modal_state_space(one_mode(), inputs({"f=b:rz", "t=torque(b:rz, c:rz)"}),
                                             outputs({"x=a:uy", "v=a:uy:vel", "acc=a:uy:acc"}),
                                             ModalDamping::uniform(kZeta));
  for (const double w : {1.0, 29.0, 30.0, 31.0, 1e3}) {
    const Complex s(0.0, w);
    const Complex denominator = s * s + 2.0 * kZeta * kOmega * s + kOmega * kOmega;
    const ComplexMatrix H = testing::transfer_function(plant.sys, s);
    ComplexMatrix expected(3, 2);
    for (int k = 0; k < 3; ++k) {
      const Complex power = std::pow(s, k);
      expected(k, 0) = power * 0.7 * -1.3 / denominator;
      expected(k, 1) = power * 0.7 * (-1.3 - 0.4) / denominator;
    }
    EXPECT_TRUE(testing::complex_near(H, expected, kClosedForm)) << "w = " << w;
  }
}

// Oracle: closed form. A base acceleration a_b drives the relative coordinate with −Γ a_b, so
// H_rel = −sᵏ φ Γ / (s² + 2ζωs + ω²); the absolute output adds the base motion a_b/s^(2−k) at a
// DOF in the base direction (1/s², 1/s, 1), none at a rotation.
TEST(ModalStateSpace, BaseExcitationRelativeAndAbsolute) {
  constexpr double kGamma = 0.9;
  const ModalModel m = one_mode().with_participation("uy", Eigen::RowVectorXd::Constant(1, kGamma));
  const ModalPlant plant =
      modal_state_space(m, inputs({"ab=base(uy):disturbance", "f=b:rz"}),
                        outputs({"x=a:uy", "xr=a:uy:disp:rel", "v=a:uy:vel", "vr=a:uy:vel:relative",
                                 "acc=a:uy:acc", "accr=a:uy:acc:rel", "rot=b:rz"}),
                        ModalDamping::uniform(kZeta));
  EXPECT_EQ(plant.base_states, 2);
  ASSERT_EQ(plant.sys.nx(), 4);
  EXPECT_EQ(plant.sys.state_names()[2], "ab_x");
  EXPECT_EQ(plant.sys.state_names()[3], "ab_v");
  for (const double w : {0.5, 30.0, 200.0}) {
    const Complex s(0.0, w);
    const Complex modal = 1.0 / (s * s + 2.0 * kZeta * kOmega * s + kOmega * kOmega);
    const ComplexMatrix H = testing::transfer_function(plant.sys, s);
    for (int k = 0; k < 3; ++k) {
      const Complex relative = -std::pow(s, k) * 0.7 * kGamma * modal;
      EXPECT_LT(std::abs(H(2 * k + 1, 0) - relative), kClosedForm * std::abs(relative));
      const Complex absolute = relative + std::pow(s, k - 2);
      EXPECT_LT(std::abs(H(2 * k, 0) - absolute), kClosedForm * std::abs(absolute));
      // the force input sees no base motion
      EXPECT_LT(std::abs(H(2 * k, 1) - H(2 * k + 1, 1)), kClosedForm * std::abs(H(2 * k, 1)));
    }
    const Complex rotation = -(-1.3) * kGamma * modal;  // a rotation: no base motion
    EXPECT_LT(std::abs(H(6, 0) - rotation), kClosedForm * std::abs(rotation));
  }
}

// Oracle: the contract — rigid modes (ω = 0) first and counted; their blocks [0 1; 0 0].
TEST(ModalStateSpace, CountsRigidModes) {
  const ModalModel m(Eigen::Vector3d(0.0, 0.0, 5.0), {"a:uy"}, Eigen::RowVector3d(1.0, 2.0, 3.0));
  const ModalPlant plant =
      modal_state_space(m, inputs({"a:uy"}), outputs({"a:uy"}), ModalDamping::uniform(kZeta));
  EXPECT_EQ(plant.rigid_modes, 2);
  EXPECT_EQ(plant.base_states, 0);
  EXPECT_TRUE(plant.sys.A().topLeftCorner(4, 4).isApprox(
      (Eigen::Matrix4d() << 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0).finished()));
  EXPECT_EQ(plant.sys.A()(5, 4), -25.0);
}

// The message of the InvalidArgument that `build` throws (fails the test if none).
template <class Build>
std::string message(Build build) {
  try {
    build();
  } catch (const InvalidArgument& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InvalidArgument";
  return {};
}

// Oracle: the messages documented in modal_state_space.hpp and plant_spec.hpp.
TEST(ModalStateSpace, BadSpecsNameTheSpec) {
  const ModalModel m = one_mode();
  const ModalDamping damping = ModalDamping::uniform(kZeta);
  const auto build = [&](std::vector<std::string> in, std::vector<std::string> out) {
    return
        [&m, &damping, in, out] { (void)modal_state_space(m, inputs(in), outputs(out), damping); };
  };
  EXPECT_THAT(message(build({"tip:uy"}, {"a:uy"})),
              AllOf(HasSubstr("unknown DOF 'tip:uy'"), HasSubstr("a:uy, b:rz, c:rz")));
  EXPECT_THAT(message(build({"base(uy)"}, {"a:uy"})),
              AllOf(HasSubstr("'uy'"), HasSubstr("carries: none")));
  EXPECT_THAT(message(build({"b:rz"}, {"a:uy:rel"})),
              AllOf(HasSubstr("a:uy"), HasSubstr("relative output only with a base input")));
  EXPECT_THAT(message(build({"u=b:rz", "u=c:rz"}, {"a:uy"})), HasSubstr("unique name"));
  EXPECT_THAT(message(build({"b:rz"}, {})), HasSubstr("at least one output"));
  EXPECT_THAT(message(build({"t=torque(b:rz,b:rz)"}, {"a:uy"})), HasSubstr("two different DOFs"));
  const ModalModel unnamed =
      ModalModel(Eigen::VectorXd::Constant(1, kOmega), {"tip_disp"}, Eigen::MatrixXd::Ones(1, 1))
          .with_participation("uy", Eigen::RowVectorXd::Ones(1));
  EXPECT_THAT(message([&] {
                (void)modal_state_space(unnamed, inputs({"base(uy)"}), outputs({"tip_disp"}),
                                        damping);
              }),
              AllOf(HasSubstr("'tip_disp'"), HasSubstr("component")));
  EXPECT_THAT(message([&] {
                (void)modal_state_space(m, inputs({"b:rz"}), outputs({"a:uy"}),
                                        ModalDamping::per_mode(Eigen::Vector2d(0.1, 0.1)));
              }),
              HasSubstr("expected 1 (one per mode), got 2"));
}

}  // namespace
}  // namespace quell
