// The model comparisons of thesis sections 3.9–3.11 (Tables 3.4–3.6), end to end through the
// library: the full modal state-space model, the BMDC model (rigid modes split off, the
// oscillatory part balanced and reduced by matched DC gain, rigid modes re-attached) and the
// modal "Truncated" model, each simulated (lsim) with the thesis's kind of excitation and
// compared by the normalized RMS of eq. 3-47 with the "FEA transient": Newmark (γ = 0.005) on
// the modal equations of the same modes, as ANSYS's mode-superposition transient.
//
// Oracles: the thesis's qualitative result (Tables 3.5, 3.6: the full model matches the
// transient, BMDC is closer to it than Truncated), with our measured values as bounds; the full
// model against the converged Newmark reference checks both (two methods, one model).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/modal/second_order_model.hpp"
#include "quell/reduction/modal_truncation.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell/simulation/compare_models.hpp"
#include "quell/simulation/newmark.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/spec_lists.hpp"

namespace quell {
namespace {

constexpr double kZeta = 5e-5;  // thesis section 3.8
constexpr double kPi = std::numbers::pi;

struct Case {
  std::string table;                // examples/...
  std::vector<std::string> inputs;  // plant specs
  std::string output;               // output spec
  std::string excited;              // the input the excitation drives
  double dt, duration;              // thesis sections 3.9–3.11 (the grid is dt / kRefine)
  double (*excitation)(double);     // the "arbitrary" excitation
  Eigen::Index bmdc_order;          // states of the BMDC model
  RigidSelection rigid;             // the thesis's rigid modes
  Eigen::Index truncated_modes;     // modes of the Truncated model
};

struct Table {
  double full, bmdc, truncated;  // normalized RMS, as Tables 3.4–3.6
};

// At the thesis's own steps Newmark's phase error on the modes near 1000 rad/s (ωΔt ≈ 0.5)
// is as large as the reduction errors being compared; on a 20 times finer grid the reference
// is converged (the full model then agrees with it to ~7% of the worst model's error or better)
// and the comparison measures the reductions.
constexpr int kRefine = 20;

TimeSeries excitation(const Case& c, const std::vector<std::string>& names) {
  const double dt = c.dt / kRefine;
  const auto samples = static_cast<Eigen::Index>(std::lround(c.duration / dt)) + 1;
  const Vector t = Vector::LinSpaced(samples, 0.0, dt * double(samples - 1));
  Matrix u = Matrix::Zero(samples, Eigen::Index(names.size()));
  const auto j = std::find(names.begin(), names.end(), c.excited) - names.begin();
  for (Eigen::Index k = 0; k < samples; ++k) u(k, j) = c.excitation(t(k));
  return TimeSeries(t, u, names);
}

Table compare(const Case& c) {
  const std::vector<InputSpec> inputs = testing::inputs(c.inputs);
  const std::vector<OutputSpec> outputs = testing::outputs({c.output});
  const ModalModel modes = read_modal_table(testing::example(c.table));
  const ModalDamping damping = ModalDamping::uniform(kZeta);

  const StateSpace full = modal_state_space(modes, inputs, outputs, damping).sys;
  const StateSpace bmdc = reduce(full, {.method = ReductionMethod::match_dc,
                                        .order = c.bmdc_order,
                                        .rigid = c.rigid,
                                        .compute_hinf_error = false})
                              .sys;
  const StateSpace truncated = modal_truncation(full, c.truncated_modes);

  const SecondOrderSystem modal_equations = second_order_model(modes, inputs, outputs, damping);
  const TimeSeries u = excitation(c, full.input_names());
  const TimeSeries reference = newmark(modal_equations, u);  // γ = 0.005
  const ModelComparison r =
      compare_models(reference, {full, bmdc, truncated}, u, full.output_names()[0]);
  std::cout << c.table << ": normalized RMS full " << r.normalized_rms(0) << ", BMDC "
            << r.normalized_rms(1) << ", Truncated " << r.normalized_rms(2) << " (RMS "
            << r.rms.transpose() << ")\n";
  return {r.normalized_rms(0), r.normalized_rms(1), r.normalized_rms(2)};
}

// Moment at L/6 in [−10, 10] N·m over 0.5 s (thesis Fig. 3.8c).
double cantilever_moment(double t) {
  return 6.0 * std::sin(2 * kPi * 5 * t) + 4.0 * std::sin(2 * kPi * 23 * t + 1.0);
}
// Force on link 1 in [−10, 10] N over 0.5 s (thesis Fig. 3.11c).
double two_link_force(double t) {
  return 5.0 * std::sin(2 * kPi * 7 * t) + 3.0 * std::sin(2 * kPi * 31 * t + 0.5) +
         2.0 * std::sin(2 * kPi * 47 * t + 2.0);
}
// Force on the base in [−2, 2] kN near 25 Hz over 0.2 s (thesis Fig. 3.14c).
double five_dof_force(double t) {
  return 1500.0 * std::sin(2 * kPi * 25 * t) + 500.0 * std::sin(2 * kPi * 60 * t + 1.0);
}

TEST(ThesisComparison, CantileverTable34BmdcHalvesTruncatedError) {
  // Thesis Table 3.4: 1, 0.9960, 0.9966 — no model stands out on the simple beam, against an
  // ANSYS reference at 5e-3 s. Against a converged reference the full model is exact up to
  // Newmark's error, and BMDC (the same two modes plus the matched static contribution of the
  // other 18) halves the Truncated model's error: measured 0.065, 0.505, 1.
  const Table t = compare({.table = "cantilever/cantilever_modes.csv",
                           .inputs = {"u=rot_L6"},
                           .output = "y=tip_disp",
                           .excited = "u",
                           .dt = 5e-4,
                           .duration = 0.5,
                           .excitation = cantilever_moment,
                           .bmdc_order = 4,
                           .rigid = {},
                           .truncated_modes = 2});
  EXPECT_LT(t.full, 0.1);
  EXPECT_LT(t.bmdc, 0.6);
  EXPECT_DOUBLE_EQ(t.truncated, 1.0);
}

TEST(ThesisComparison, TwoLinkTable35BmdcBelowTruncated) {
  // Thesis Table 3.5: full 0.0471, BMDC 0.2612, Truncated 1 (4 modes each for BMDC and
  // Truncated: 2 rigid + 2 balanced vs the first 4). Measured 0.067, 0.729, 1: BMDC keeps the
  // same two flexible modes as Truncated (167.7 and 290.2 rad/s) plus the static contribution of
  // the other 16; this excitation (7, 31, 47 Hz) also drives modes 5–6 dynamically.
  const Table t = compare({.table = "two_link/twolink_modes.csv",
                           .inputs = {"tau1=hinge_rot", "d=L6_disp:disturbance", "tau2=middle_rot"},
                           .output = "tip=tip_disp",
                           .excited = "d",
                           .dt = 5e-4,
                           .duration = 0.5,
                           .excitation = two_link_force,
                           .bmdc_order = 8,
                           .rigid = {},
                           .truncated_modes = 4});
  EXPECT_LT(t.full, 0.1);
  EXPECT_LT(t.bmdc, 0.8);
  EXPECT_DOUBLE_EQ(t.truncated, 1.0);
}

TEST(ThesisComparison, FiveDofTable36BmdcFarBelowTruncated) {
  // Thesis Table 3.6: full 0.0765, BMDC 0.0573, Truncated 1; the thesis keeps modes 1, 2, 4
  // unbalanced (5 modes each). Measured 0.0003, 0.090, 1.
  RigidSelection thesis_rigid;
  thesis_rigid.rule = RigidSelection::Rule::modes;
  thesis_rigid.modes = {1, 2, 4};
  const Table t = compare({.table = "five_dof/fivedof_modes.csv",
                           .inputs = {"d=dof1:disturbance", "m2=dof6", "m3=dof7"},
                           .output = "tip=dof3",
                           .excited = "d",
                           .dt = 1e-3,
                           .duration = 0.2,
                           .excitation = five_dof_force,
                           .bmdc_order = 10,
                           .rigid = thesis_rigid,
                           .truncated_modes = 5});
  EXPECT_LT(t.full, 0.01);
  EXPECT_LT(t.bmdc, 0.15);
  EXPECT_DOUBLE_EQ(t.truncated, 1.0);
}

}  // namespace
}  // namespace quell
