// Tests of the case-field overrides. Oracles: the expected YAML texts written out by hand (the
// scalar replaced, every other byte as it was), and the case reader's own message for a value
// it refuses, at the field's line and column in the original file.
#include <gtest/gtest.h>

#include "quell/base/error.hpp"
#include "quell/study/case_reader.hpp"
#include "quell/sweep/case_override.hpp"
#include "quell_test/sweep_case.hpp"
#include "thrown_message.hpp"

namespace quell::sweep {
namespace {

using testing::thrown_message;

constexpr std::string_view kOverrideText = R"(model:
  zeta: 0.02   # damping
  source: modes.csv
  rayleigh: [1, 2e-5]
excitation:
  sines: [[6, 5, 0], [4, 23, 1]]
controller:
  weights:
    effort: {dc: 0.01, crossover: 70}
    label: '3'
)";

TEST(CaseOverride, ReplacesOnlyTheScalars) {
  const std::string result =
      override_fields(kOverrideText, "case.yaml",
                      {"model.zeta", "excitation.sines[1][0]",
                       "controller.weights.effort.crossover", "model.rayleigh[1]"},
                      {0.125, 1e-7, 80, 3});
  EXPECT_EQ(result, R"(model:
  zeta: 0.125   # damping
  source: modes.csv
  rayleigh: [1, 3]
excitation:
  sines: [[6, 5, 0], [1e-07, 23, 1]]
controller:
  weights:
    effort: {dc: 0.01, crossover: 80}
    label: '3'
)");
}

TEST(CaseOverride, ListsTheNumericFields) {
  EXPECT_EQ(numeric_fields(kOverrideText, "case.yaml"),
            (std::vector<std::string>{
                "model.zeta", "model.rayleigh[0]", "model.rayleigh[1]", "excitation.sines[0][0]",
                "excitation.sines[0][1]", "excitation.sines[0][2]", "excitation.sines[1][0]",
                "excitation.sines[1][1]", "excitation.sines[1][2]", "controller.weights.effort.dc",
                "controller.weights.effort.crossover"}));
}

TEST(CaseOverride, BadPathsAreNamed) {
  auto message = [](const std::string& path) {
    return thrown_message<InvalidArgument>(
        [&] { (void)override_fields(kOverrideText, "case.yaml", {path}, {1.0}); });
  };
  EXPECT_EQ(message("model.zetta"),
            "--over model.zetta: case.yaml has no field model.zetta (did you mean 'model.zeta'?)");
  EXPECT_EQ(message("model.source"),
            "--over model.source: in case.yaml this is 'modes.csv', not a number");
  EXPECT_EQ(message("controller.weights.label"),
            "--over controller.weights.label: in case.yaml this is '3', not a number");
  EXPECT_EQ(message("controller.weights"),
            "--over controller.weights: in case.yaml this is a map, not a number");
  EXPECT_EQ(message("excitation.sines[1]"),
            "--over excitation.sines[1]: in case.yaml this is a list, not a number");
  EXPECT_EQ(message("excitation.sines[2][0]"),
            "--over excitation.sines[2][0]: case.yaml has no entry [2] there (the list has 2)");
  EXPECT_EQ(message("model.zeta[0]"),
            "--over model.zeta[0]: case.yaml has no entry [0] there (not a list)");
  EXPECT_EQ(message("model..zeta"), "--over model..zeta: an empty name in the path");
  EXPECT_EQ(message("excitation.sines[x]"),
            "--over excitation.sines[x]: a list index is [N], N a whole number from 0");
  // No ']' (the fuzz finding fuzz/regressions/sweep_variable) and an empty index.
  EXPECT_EQ(message("excitation.sines[2"),
            "--over excitation.sines[2: a list index is [N], N a whole number from 0");
  EXPECT_EQ(message("excitation.sines[]"),
            "--over excitation.sines[]: a list index is [N], N a whole number from 0");
}

TEST(CaseOverride, TheCaseReaderChecksEveryValue) {
  // The reader's message for a negative ζ, at the line and column of zeta in the file (line 4,
  // column 9 of small_case_text): the override keeps every position.
  const std::string text = testing::small_case_text();
  const std::string negative = override_fields(text, "small.yaml", {"model.zeta"}, {-1.0});
  const std::string message =
      thrown_message<FileError>([&] { (void)study::parse_case(negative, "small.yaml"); });
  EXPECT_EQ(message, "small.yaml:4:9: model.zeta: must be >= 0, found -1");
}

}  // namespace
}  // namespace quell::sweep
