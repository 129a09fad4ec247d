// Second-order models of plant specs: the modal builder against the modal state-space model,
// the FE builder against beam theory, participation factors against their completeness sum.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <random>

#include "lti/transfer_function.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/modal/participation.hpp"
#include "quell/modal/second_order_model.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/spec_lists.hpp"
#include "quell_test/structures.hpp"

namespace quell {
namespace {

using testing::example;
using ::testing::HasSubstr;

using testing::inputs;
using testing::outputs;

// H(s) of a second-order system by a dense solve of (s²M + sC + K) q = F, with the base motion
// of absolute outputs (base_acceleration · s⁰, base_velocity / s, base_displacement / s²).
ComplexMatrix second_order_response(const SecondOrderSystem& sys, Complex s) {
  const ComplexMatrix dynamic = s * s * Eigen::MatrixXd(sys.M).cast<Complex>() +
                                s * Eigen::MatrixXd(sys.C).cast<Complex>() +
                                Eigen::MatrixXd(sys.K).cast<Complex>();
  const ComplexMatrix q = dynamic.partialPivLu().solve(sys.F.cast<Complex>());
  const ComplexMatrix output_map =
      sys.Cd.cast<Complex>() + s * sys.Cv.cast<Complex>() + s * s * sys.Ca.cast<Complex>();
  return output_map * q + sys.base_acceleration.cast<Complex>() +
         sys.base_velocity.cast<Complex>() / s + sys.base_displacement.cast<Complex>() / (s * s);
}

// A seeded modal model: one rigid mode and four flexible ones, three DOFs, Γ_uy.
ModalModel random_modal_model() {
  std::mt19937 generator(20261213);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd omega(5);
  omega << 0.0, 12.0, 55.0, 140.0, 900.0;
  Eigen::MatrixXd rows(3, 5);
  for (Eigen::Index i = 0; i < rows.size(); ++i) rows(i) = uniform(generator);
  Eigen::RowVectorXd gamma(5);
  for (Eigen::Index i = 0; i < gamma.size(); ++i) gamma(i) = uniform(generator);
  return ModalModel(omega, {"a:uy", "b:rz", "c:ux"}, rows).with_participation("uy", gamma);
}

// A model's frequency response through two different realizations (a dense solve of the
// second-order pencil, a dense solve of sI − A): the same up to rounding, ~1e-13 here.
constexpr double kTwoRealizations = 1e-11;

// Oracle: a second method — the modal second-order system and the modal state-space model of
// the same specs have the same frequency response (each is Σ_k sⁱ c_k b_k / (s² + 2ζω_k s + ω_k²)
// plus the base motion, with a different realization).
TEST(SecondOrderModel, ModalModelMatchesModalStateSpace) {
  const ModalModel m = random_modal_model();
  const auto in = inputs({"f=a:uy", "t=torque(b:rz,c:ux)", "ab=base(uy):disturbance"});
  const auto out = outputs({"a:uy", "ar=a:uy:rel", "v=a:uy:vel", "acc=a:uy:acc",
                            "accr=a:uy:acc:rel", "b:rz:vel", "c:ux:acc"});
  const ModalDamping damping = ModalDamping::uniform(0.02);
  const SecondOrderSystem second_order = second_order_model(m, in, out, damping);
  const ModalPlant plant = modal_state_space(m, in, out, damping);
  EXPECT_EQ(second_order.input_names, plant.sys.input_names());
  EXPECT_EQ(second_order.output_names, plant.sys.output_names());
  EXPECT_EQ(second_order.base_acceleration(3, 2), 1.0);
  EXPECT_EQ(second_order.base_acceleration(4, 2), 0.0);
  for (const double w : {0.3, 12.0, 60.0, 5e3}) {
    const Complex s(0.0, w);
    EXPECT_TRUE(testing::complex_near(second_order_response(second_order, s),
                                      testing::transfer_function(plant.sys, s), kTwoRealizations))
        << "w = " << w;
  }
}

struct Cantilever {
  fem::FeModel fe = fem::assemble(fem::read_structure(example("cantilever/structure.yaml")));
  double EI = testing::kE * testing::kInertia;
  double rhoA = testing::kRho * testing::kArea;
  double L = testing::kLength;
};

// Static solves of the 126-DOF cantilever: K's condition number is ~1e9, so ~1e-7 relative.
constexpr double kStatic = 1e-8;

// Oracle: beam theory (Euler-Bernoulli; Hermite elements are nodally exact for these loads).
// A unit tip force deflects the tip by PL³/(3EI); a unit base acceleration loads the beam with
// −ρA per unit length, a static relative tip deflection −ρA L⁴/(8EI) (consistent mass = the
// consistent load of a uniform load).
TEST(SecondOrderModel, FeCantileverStaticDeflections) {
  const Cantilever c;
  const SecondOrderSystem sys = second_order_model(c.fe, inputs({"P=tip:uy", "ab=base(uy)"}),
                                                   outputs({"tip:uy:rel"}), RayleighDamping{});
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> K(sys.K);
  const Eigen::MatrixXd q = K.solve(sys.F);
  const double tip_force = (sys.Cd * q.col(0))(0), tip_base = (sys.Cd * q.col(1))(0);
  EXPECT_NEAR(tip_force, c.L * c.L * c.L / (3.0 * c.EI), kStatic * tip_force);
  const double uniform = -c.rhoA * std::pow(c.L, 4) / (8.0 * c.EI);
  EXPECT_NEAR(tip_base, uniform, kStatic * std::abs(uniform));
}

// Oracle: the transmissibility of a base-excited structure tends to 1 as ω → 0 (the structure
// moves with its base); the relative acceleration tends to 0 as ω².
TEST(SecondOrderModel, FeBaseExcitationTransmissibilityAtLowFrequency) {
  const Cantilever c;
  const SecondOrderSystem sys =
      second_order_model(c.fe, inputs({"ab=base(uy):disturbance"}),
                         outputs({"tip:uy:acc", "r=tip:uy:acc:rel"}), {.alpha = 0.0, .beta = 1e-6});
  const ComplexMatrix H = second_order_response(sys, Complex(0.0, 1e-2));
  EXPECT_NEAR(std::abs(H(0, 0)), 1.0, 1e-6);  // |H_rel| ~ (ω/ω₁)² (ρAL⁴/8EI)/... ≈ 1e-8
  EXPECT_LT(std::abs(H(1, 0)), 1e-6);
  // damping C = fe.C + αM + βK
  EXPECT_NEAR(Eigen::MatrixXd(sys.C - 1e-6 * c.fe.K).norm(), 0.0,
              1e-12 * Eigen::MatrixXd(sys.C).norm());
}

// Oracle: completeness of the modes (Chopra 13.2.5): with all n modes (ZZᵀ = M⁻¹) the
// participation factors of the base load L = M r satisfy Σ_k Γ_k² = Lᵀ M⁻¹ L (a sparse solve);
// r agrees with one taken independently from the DOF names.
TEST(Participation, FactorsOfAllModesAreComplete) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(testing::cantilever_yaml(10)));
  const ModalSolution s = modal_analysis(fe, {.modes = 0, .method = EigenMethod::dense});
  const auto factors = participation_factors(fe, s);
  ASSERT_EQ(factors.size(), 2u);  // the clamp fixes ux and uy
  Eigen::VectorXd r = Eigen::VectorXd::Zero(fe.dofs.size());
  for (Eigen::Index i = 0; i < r.size(); ++i)
    if (fe.dofs.names()[std::size_t(i)].ends_with(":uy")) r[i] = 1.0;
  EXPECT_EQ(rigid_translation(fe, fem::Component::uy), r);
  const Eigen::VectorXd load = base_inertia_load(fe, fem::Component::uy);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> M(fe.M);
  const double complete = load.dot(M.solve(load));
  EXPECT_NEAR(factors.at("uy").squaredNorm(), complete, 1e-10 * complete);
  // Its translational rows carry the beam's mass ρAL but the half element at the clamp (the
  // consistent load ∫Nᵢ ρA dx of the free nodes; 10 elements of 0.1 m).
  EXPECT_NEAR(r.dot(load), testing::kRho * testing::kArea * (1.0 - 0.05), 1e-12);
  const ModalModel m = with_participation(modal_model(s, fe.dofs, {"tip:uy"}), fe, s);
  EXPECT_EQ(m.participation("uy"), factors.at("uy"));
  EXPECT_THAT([&] { (void)m.participation("uz"); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("carries: ux, uy")));
}

// Oracle: the contract of second_order_model — bad inputs name the spec.
TEST(SecondOrderModel, BadSpecsNameTheSpec) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(testing::two_link_yaml(4)));
  const auto message = [&](std::vector<std::string> in, std::vector<std::string> out) {
    try {
      (void)second_order_model(fe, inputs(in), outputs(out), RayleighDamping{});
    } catch (const InvalidArgument& error) {
      return std::string(error.what());
    }
    return std::string("no InvalidArgument");
  };
  EXPECT_THAT(message({"base(uz)"}, {"tip:uy"}), HasSubstr("a support fixes, got uz"));
  EXPECT_THAT(message({"t=torque(tip:uy,tip:uy )"}, {"tip:uy"}), HasSubstr("two different DOFs"));
  EXPECT_THAT(message({"t=torque(joint1:ux,joint1:uy)"}, {"tip:uy"}), HasSubstr("same DOF"));
  EXPECT_THAT(message({"nowhere:uy"}, {"tip:uy"}), HasSubstr("input 'nowhere:uy'"));
  EXPECT_THAT(message({"tip:uy"}, {"tip:uq"}), HasSubstr("output 'tip:uq:disp:abs'"));
  const ModalModel m = random_modal_model();
  EXPECT_THAT(
      [&] {
        (void)second_order_model(m, inputs({"base(ux)"}), outputs({"a:uy"}),
                                 ModalDamping::uniform(0.01));
      },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("carries: uy")));
}

}  // namespace
}  // namespace quell
