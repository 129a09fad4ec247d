// The update-targets file (quell/updating/update_targets.hpp, docs/update-targets.md). Oracle:
// the values and entries the text states; every error message names FILE:LINE:COLUMN: FIELD.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "quell/base/error.hpp"
#include "quell/updating/update_targets.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using quell::testing::thrown_message;
using ::testing::HasSubstr;

TEST(UpdateTargets, ReadsEachPairing) {
  const UpdateTargets order = parse_update_targets(R"(
targets:
  - {frequency: 26.69}
  - {frequency: 46.18, weight: 2}
)");
  EXPECT_EQ(order.pairing, TargetPairing::order);
  ASSERT_EQ(order.targets.size(), 2u);
  EXPECT_EQ(order.targets[1].frequency, 46.18);
  EXPECT_EQ(order.targets[1].weight, 2.0);
  EXPECT_EQ(order.targets[0].weight, 1.0);

  const UpdateTargets mac = parse_update_targets(R"(
pairing: mac
mac_threshold: 0.7
dofs: [tip:uy, joint1:rz]
targets:
  - {frequency: 26.69, shape: [-1.01, -4.77]}
)");
  EXPECT_EQ(mac.pairing, TargetPairing::mac);
  EXPECT_EQ(mac.dofs, (std::vector<std::string>{"tip:uy", "joint1:rz"}));
  EXPECT_EQ(mac.mac_threshold, 0.7);
  EXPECT_EQ(mac.targets[0].shape, (Vector(2) << -1.01, -4.77).finished());

  const UpdateTargets kind = parse_update_targets(R"(
pairing: kind
targets: [{frequency: 8.312, kind: lateral}, {frequency: 9.797, kind: vertical},
          {frequency: 60.11, kind: ball_screw}]
)");
  EXPECT_EQ(kind.targets[0].kind, ModeKind::lateral);
  EXPECT_EQ(kind.targets[1].kind, ModeKind::vertical);
  EXPECT_EQ(kind.targets[2].kind, ModeKind::part);  // a part of the structure (Table 2.2)
  EXPECT_EQ(kind.targets[2].part, "ball_screw");
  EXPECT_EQ(target_kind_name(kind.targets[2]), "ball_screw");
  EXPECT_EQ(target_kind_name(kind.targets[0]), "lateral");

  const UpdateTargets mode =
      parse_update_targets("pairing: mode\ntargets: [{frequency: 3, mode: 4}]");
  EXPECT_EQ(mode.targets[0].mode, 4);
}

TEST(UpdateTargets, BadFilesNameThePlace) {
  auto message = [](std::string_view text) {
    return thrown_message<FileError>([&] { parse_update_targets(text, "t.yaml"); });
  };
  EXPECT_EQ(message("targets: [{frequency: -3}]"),
            "t.yaml:1:23: targets[0].frequency: must be > 0, found -3");
  EXPECT_THAT(message("targets: []"), HasSubstr("targets: expected a non-empty list"));
  EXPECT_THAT(message("pairing: macc\ntargets: [{frequency: 3}]"),
              HasSubstr("unknown pairing 'macc' (did you mean 'mac'?)"));
  EXPECT_THAT(
      message("targets: [{frequency: 3, mode: 2}]"),
      HasSubstr("targets[0].mode: 'mode' is for pairing mode, but the file pairs by order"));
  EXPECT_THAT(message("pairing: mode\ntargets: [{frequency: 3}]"),
              HasSubstr("targets[0]: missing"));
  EXPECT_THAT(message("pairing: kind\ntargets: [{frequency: 3, kind: rigid}]"),
              HasSubstr("unknown kind 'rigid'"));
  EXPECT_THAT(message("pairing: kind\ntargets: [{frequency: 3, kind: vertcal}]"),
              HasSubstr("unknown kind 'vertcal' (did you mean 'vertical'?)"));
  EXPECT_THAT(message("pairing: mac\ndofs: [a:uy, b:uy]\ntargets: [{frequency: 3, shape: [1]}]"),
              HasSubstr("targets[0].shape: expected 2 values (one per entry of dofs), found 1"));
  EXPECT_THAT(message("pairing: mac\ndofs: [a:uy]\ntargets: [{frequency: 3, shape: [0]}]"),
              HasSubstr("a mode row of zeros"));
  EXPECT_THAT(message("pairing: mac\ntargets: [{frequency: 3, shape: [0]}]"), HasSubstr("dofs"));
  EXPECT_THAT(message("targets: [{frequency: 3, wieght: 2}]"), HasSubstr("did you mean 'weight'"));
  EXPECT_THAT(message("mac_threshold: 2\ntargets: [{frequency: 3}]"),
              HasSubstr("must be in [0, 1], found 2"));
}

}  // namespace
}  // namespace quell
