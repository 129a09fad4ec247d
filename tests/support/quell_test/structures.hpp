// Structure files of the thesis's test cases (Table 3.1: 1 m, 10×10 mm, steel), as YAML text
// with a chosen mesh.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace quell::testing {

inline constexpr double kE = 2.0e11, kRho = 7850.0, kWidth = 0.01, kLength = 1.0;
inline constexpr double kArea = kWidth * kWidth;
inline constexpr double kInertia = kWidth * kWidth * kWidth * kWidth / 12.0;

// The cantilever of thesis Table 3.1; `section` is a YAML section definition.
inline std::string cantilever_yaml(int elements, const std::string& section =
                                                     "{shape: rectangle, width: 0.01, "
                                                     "height: 0.01}") {
  return fmt::format(R"(
materials: {{steel: {{E: 2.0e11, rho: 7850}}}}
sections: {{bar: {}}}
nodes: {{base: [0, 0], tip: [1, 0]}}
links: {{beam: {{from: base, to: tip, material: steel, section: bar, elements: {}}}}}
supports: {{base: fixed}}
)",
                     section, elements);
}

// The 2L2JM of thesis section 3.2: two such links, pinned at joint 1, free hinge at joint 2.
inline std::string two_link_yaml(int elements_per_link) {
  return fmt::format(R"(
mechanisms: 2
materials: {{steel: {{E: 2.0e11, rho: 7850}}}}
sections: {{bar: {{shape: rectangle, width: 0.01, height: 0.01}}}}
nodes: {{joint1: [0, 0], joint2: [1, 0], tip: [2, 0]}}
links:
  link1: {{from: joint1, to: joint2, material: steel, section: bar, elements: {0}}}
  link2: {{from: joint2, to: tip, material: steel, section: bar, elements: {0}}}
joints: {{joint2: {{type: revolute, node: joint2}}}}
supports: {{joint1: pinned}}
)",
                     elements_per_link);
}

// The 2L2JM of two_link_yaml with the second link turned by theta2 [rad] in the drawing.
inline std::string bent_two_link_yaml(int elements, double theta2) {
  std::string yaml = two_link_yaml(elements);
  const std::string tip = "tip: [2, 0]";
  yaml.replace(yaml.find(tip), tip.size(),
               fmt::format("tip: [{:.17g}, {:.17g}]", 1.0 + std::cos(theta2), std::sin(theta2)));
  return yaml;
}

}  // namespace quell::testing
