// quell::parse_weight, the text of `--ws`, `--wu`, `--wt` (quell augw, mixsyn). Oracles: a gain's
// D; for dc,wc,hf the three defining gains of MATLAB makeweight, |W(0)| = dc, |W(j·wc)| = 1,
// |W(j∞)| = hf, evaluated from the matrices as D + C(sI − A)⁻¹B; each documented error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <string>

#include "quell/base/error.hpp"
#include "quell/control/weight_text.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using testing::thrown_message;

// Rounding of the closed-form pole and the 1×1 resolvent.
constexpr double kGainTolerance = 1e-12;
// s = j·1e12·wc: |W(j∞)| is reached to ~ω₀/ω ≈ 1e-11 relative.
constexpr double kInfinity = 1e12;

Complex evaluate(const StateSpace& W, Complex s) {
  const Eigen::Index n = W.nx();
  const ComplexMatrix resolvent =
      (s * ComplexMatrix::Identity(n, n) - W.A().cast<Complex>()).inverse();
  return (W.D().cast<Complex>() + W.C().cast<Complex>() * resolvent * W.B().cast<Complex>())(0, 0);
}

std::string message_of(const std::string& field, const std::string& text) {
  return thrown_message<InvalidArgument>([&] { parse_weight(field, text); });
}

TEST(WeightText, AGainIsAStaticWeight) {
  for (const auto& [text, gain] : {std::pair{"0.01", 0.01}, {"+250", 250.0}, {" 3 ", 3.0}}) {
    const StateSpace W = parse_weight("--wu", text);
    EXPECT_EQ(W.nx(), 0) << text;
    ASSERT_EQ(W.D().size(), 1) << text;
    EXPECT_EQ(W.D()(0, 0), gain) << text;
  }
}

TEST(WeightText, ThreeValuesAreMakeweightsGains) {
  for (const auto& [text, dc, wc, hf] :
       {std::tuple{"1000,10,0.1", 1000.0, 10.0, 0.1}, {"0.1, 50, 100", 0.1, 50.0, 100.0}}) {
    const StateSpace W = parse_weight("--ws", text);
    EXPECT_EQ(W.nx(), 1) << text;
    EXPECT_NEAR(std::abs(evaluate(W, 0.0)), dc, kGainTolerance * dc) << text;
    EXPECT_NEAR(std::abs(evaluate(W, Complex(0.0, wc))), 1.0, kGainTolerance) << text;
    EXPECT_NEAR(std::abs(evaluate(W, Complex(0.0, kInfinity * wc))), hf, 1e-10 * std::max(dc, hf))
        << text;
  }
}

TEST(WeightText, RefusesValuesThatAreNotNumbers) {
  EXPECT_EQ(message_of("--ws", "1000,ten,0.1"),
            "--ws: expected a gain or \"dc,wc,hf\" (makeweight), got '1000,ten,0.1'");
  EXPECT_EQ(message_of("--wu", ""), "--wu: expected a gain or \"dc,wc,hf\" (makeweight), got ''");
  EXPECT_EQ(message_of("--wt", "1,,2"),
            "--wt: expected a gain or \"dc,wc,hf\" (makeweight), got '1,,2'");
  EXPECT_EQ(message_of("--wt", "+-2"),
            "--wt: expected a gain or \"dc,wc,hf\" (makeweight), got '+-2'");
  EXPECT_EQ(message_of("--ws", "Ws.json"),
            "--ws: expected a gain or \"dc,wc,hf\" (makeweight), got 'Ws.json'");
}

TEST(WeightText, RefusesAnotherCountOfValues) {
  EXPECT_EQ(message_of("--ws", "1000,10"),
            "--ws: expected 1 value (a gain) or 3 (dc,wc,hf), got 2 in '1000,10'");
  EXPECT_EQ(message_of("--ws", "1,2,3,4"),
            "--ws: expected 1 value (a gain) or 3 (dc,wc,hf), got 4 in '1,2,3,4'");
}

TEST(WeightText, RefusesNonFiniteValues) {
  EXPECT_EQ(message_of("--wu", "inf"), "--wu: 'inf' is not finite");
  EXPECT_EQ(message_of("--ws", "1000,nan,0.1"), "--ws: 'nan' is not finite");
}

TEST(WeightText, NamesTheFieldInMakeweightsErrors) {
  // dc and hf on the same side of 1: the weight never crosses |W| = 1.
  const std::string same_side = message_of("--ws", "10,1,2");
  EXPECT_THAT(same_side, ::testing::StartsWith("--ws '10,1,2': makeweight: "));
  EXPECT_THAT(message_of("--wt", "0.1,-5,10"),
              ::testing::StartsWith("--wt '0.1,-5,10': makeweight: "));
  EXPECT_THAT(message_of("--ws", "-10,1,0.1"), HasSubstr("dcgain"));
}

TEST(WeightText, RefusesTextThatIsNotUtf8) {
  EXPECT_EQ(message_of("--ws", "1\xFF"), "--ws: not UTF-8 text");
}

}  // namespace
}  // namespace quell
