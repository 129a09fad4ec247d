// A multi-model D–K design (issue 19): one controller designed against a set of plants by
// μ-synthesis on their additive cover (quell::ucover, cover_plant, musyn), and verified on every
// member. The set: the chain of series_spring_chain.hpp driven at its first mass m₀ and measured
// at its last m₂ (non-collocated), m₂ of 0.5–1.5 kg (a payload); the nominal the middle, 1 kg.
// Oracles: each member's closed-loop poles (quell::stability on the member rebuilt, independent
// of μ); robstab's margin of the cover's loop (≥ 1 certifies every plant the cover holds); the
// nominal H∞ design, unstable on a member, so that the test can fail.
#include <gtest/gtest.h>

#include <iostream>
#include <limits>

#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/musyn.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/robust_performance_plant.hpp"
#include "quell/robust/ucover.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "robust/series_spring_chain.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

const std::vector<double> kMasses = {0.5, 0.75, 1.25, 1.5};  // m₂ of the members, kg
constexpr double kNominalMass = 1.0;
// The performance weights (quell::robust_performance_plant): x₂ of 1/kWe = 10 cm per unit force at
// m₀ (the open loop's peak is 0.52–0.65 m/N), 1/kWu = 10 units of force, 1 mm of noise.
constexpr double kWe = 10.0, kWu = 0.1, kWn = 1e-3;

// u → x₂ of the chain with the mass m₂.
StateSpace chain(double m2) {
  SecondOrderSystem s = testing::series_spring_chain(100.0);
  s.F = Vector::Unit(3, 0);
  const UncertainModel model = uncertain_second_order(
      s, {lumped_mass(uncertain_range("m2", kNominalMass, 0.5, 1.5), {2}, 3)});
  return instantiate(model, {m2});
}

std::vector<StateSpace> members() {
  std::vector<StateSpace> out;
  for (const double p : kMasses) out.push_back(chain(p));
  return out;
}

// [w; d; u] → [z; e; y] of a plant with inputs [w; u] and outputs [z; y] (R channels w, z): the
// disturbance d adds to u (a force at m₀), the performance output e is y (x₂).
StateSpace with_input_disturbance(const StateSpace& P, Index R) {
  Matrix in = Matrix::Zero(R + 1, R + 2);  // [w; d; u] → [w; d + u]
  in.topLeftCorner(R, R).setIdentity();
  in(R, R) = in(R, R + 1) = 1.0;
  Matrix out = Matrix::Zero(R + 2, R + 1);  // [z; y] → [z; y; y]
  out.topLeftCorner(R, R).setIdentity();
  out(R, R) = out(R + 1, R) = 1.0;
  return series(series(StateSpace::gain(in), P), StateSpace::gain(out));
}

StateSpace gain(double g) { return StateSpace::gain(Matrix::Constant(1, 1, g)); }

StateSpace performance_plant(const StateSpace& P, Index R) {
  return robust_performance_plant(with_input_disturbance(P, R), R, 1, 1,
                                  {.We = gain(kWe), .Wu = gain(kWu), .Wn = gain(kWn)});
}

// The member's loop under K (u = K y, hinfsyn's sign): d → e, and its stability by its poles.
struct MemberLoop {
  bool stable = false;
  double hinf = 0.0;  // of d → e (inf when unstable)
};

MemberLoop member_loop(const StateSpace& G, const StateSpace& K) {
  const StateSpace loop = lft(with_input_disturbance(G, 0), K);
  const bool stable = stability(loop) == Stability::stable;
  return {.stable = stable,
          .hinf = stable ? norm_hinf(loop).value : std::numeric_limits<double>::infinity()};
}

TEST(MultiModelDesign, MusynOnTheCoverHoldsOnEveryMemberWhereHinfsynFails) {
  const StateSpace G0 = chain(kNominalMass);
  const UncertaintyCover cover = ucover(G0, members(), {.order = 2});
  std::cout << "m2 cover: W of order " << cover.W.nx() << ", touches member " << cover.worst_member
            << " at " << cover.worst_frequency << " rad/s, envelope peak "
            << cover.envelope.maxCoeff() << ", |W| peak " << cover.weight.maxCoeff() << "\n";
  const CoverPlant m = cover_plant(G0, cover);
  const StateSpace P = performance_plant(m.P, 1);
  const BlockStructure blocks = parse_block_structure("1,1;2,2");
  const MusynResult mu = musyn(P, blocks, 1, 1);
  for (const MusynIteration& it : mu.history)
    std::cout << "multi-model D-K: gamma " << it.gamma << ", peak mu " << it.peak_mu << " at "
              << it.peak_frequency << " rad/s, " << it.controller_states << " states\n";
  // The nominal design: hinfsyn on the nominal's performance plant (no cover channels).
  const HinfResult nominal = hinfsyn(performance_plant(G0, 0), 1, 1);
  std::cout << "nominal hinfsyn gamma " << nominal.gamma << "\n";

  // Robust stability of the cover's loop w → z (the cover's block only).
  const RobustStabilityMargin margin = robstab(lft(m.P, mu.K), m.blocks);
  std::cout << "cover loop margin [" << margin.lower << ", " << margin.upper << "]\n";
  EXPECT_GE(margin.lower, 1.0);

  int nominal_unstable = 0;
  for (std::size_t i = 0; i < kMasses.size(); ++i) {
    const StateSpace G = chain(kMasses[i]);
    const MemberLoop robust = member_loop(G, mu.K), plain = member_loop(G, nominal.K);
    const double open = norm_hinf(G).value;  // d → e without control
    std::cout << "m2 " << kMasses[i] << " kg: open loop |d->e| " << open << ", mu design "
              << (robust.stable ? "stable" : "unstable") << " |d->e| " << robust.hinf
              << ", nominal design " << (plain.stable ? "stable" : "unstable") << " |d->e| "
              << plain.hinf << "\n";
    EXPECT_TRUE(robust.stable) << kMasses[i];
    EXPECT_LT(robust.hinf, open) << kMasses[i];
    nominal_unstable += plain.stable ? 0 : 1;
  }
  EXPECT_GE(nominal_unstable, 1);
  const MemberLoop robust0 = member_loop(G0, mu.K), plain0 = member_loop(G0, nominal.K);
  std::cout << "nominal m2: open loop |d->e| " << norm_hinf(G0).value << ", mu design "
            << robust0.hinf << ", nominal design " << plain0.hinf << "\n";
  EXPECT_TRUE(robust0.stable && plain0.stable);
}

TEST(MultiModelDesign, PerformancePlantOfOtherSizesIsNamed) {
  const CoverPlant m = cover_plant(chain(kNominalMass), ucover(chain(kNominalMass), members()));
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] {
              robust_performance_plant(m.P, 1, 1, 1, {.We = gain(1), .Wu = gain(1), .Wn = gain(1)});
            }),
            "robust_performance_plant: P has 2 inputs and 2 outputs (expected R + nd + nu = 1 + 1 "
            "+ 1 and R + ne + ny = 1 + 1 + 1, We of ne outputs)");
}

}  // namespace
}  // namespace quell
