// Structure parameters by path (quell/fem/structure_parameter.hpp). Oracles: the values the
// structure text states (each path reads the number written in the YAML), the assembled K and M
// (a parameter set through the path changes the matrices as the same change made in the text),
// and the written text read back (the values round-trip exactly).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure_parameter.hpp"
#include "quell_test/parameter_structures.hpp"
#include "thrown_message.hpp"

namespace quell::fem {
namespace {

using quell::testing::thrown_message;
using ::testing::HasSubstr;

Structure frame() { return parse_structure(quell::testing::kParameterFrame, "frame.yaml"); }

double value(const Structure& s, std::string_view path) {
  return parameter_value(s, parse_structure_parameter(s, path));
}

TEST(StructureParameter, ReadsTheValuesTheTextStates) {
  // Oracle: the numbers written in quell::testing::kParameterFrame (and the rectangle's bh³/12 for
  // Iy).
  const Structure s = frame();
  EXPECT_EQ(value(s, "materials.alu.E"), 7.0e10);
  EXPECT_EQ(value(s, "materials.steel.rho"), 7850.0);
  EXPECT_DOUBLE_EQ(value(s, "materials.alu.G"), 7.0e10 / (2.0 * 1.33));
  EXPECT_DOUBLE_EQ(value(s, "sections.bar.Iy"), 0.01 * 0.02 * 0.02 * 0.02 / 12.0);
  EXPECT_EQ(value(s, "sections.upper.I"), 2.0e-9);
  EXPECT_EQ(value(s, "sections.upper.A"), 1.0e-4);
  EXPECT_EQ(value(s, "joints.j2.stiffness"), 150.0);
  EXPECT_EQ(value(s, "springs[0].stiffness"), 400.0);
  EXPECT_EQ(value(s, "masses[0].mass"), 0.5);
  EXPECT_EQ(value(s, "masses.tip.inertia"), 0.002);
  EXPECT_EQ(value(s, "masses.lower@L/2.mass"), 0.25);
}

TEST(StructureParameter, CanonicalPaths) {
  const Structure s = frame();
  EXPECT_EQ(parse_structure_parameter(s, "sections.upper.I").path, "sections.upper.Iy");
  EXPECT_EQ(parse_structure_parameter(s, "masses.tip.inertia").path, "masses[0].inertia_z");
  EXPECT_EQ(parse_structure_parameter(s, "masses.lower@L/2.mass").path, "masses[1].mass");
}

TEST(StructureParameter, SetChangesTheAssemblyAsTheTextWould) {
  // Oracle: the same change written in the YAML text and assembled.
  Structure s = frame();
  set_parameter_value(s, parse_structure_parameter(s, "joints.j2.stiffness"), 275.0);
  set_parameter_value(s, parse_structure_parameter(s, "masses.tip.mass"), 0.8);
  std::string text = quell::testing::kParameterFrame;
  text.replace(text.find("stiffness: 150"), 14, "stiffness: 275");
  text.replace(text.find("mass: 0.5"), 9, "mass: 0.8");
  const FeModel a = assemble(s), b = assemble(parse_structure(text));
  EXPECT_EQ((a.K - b.K).norm(), 0.0);
  EXPECT_EQ((a.M - b.M).norm(), 0.0);
}

TEST(StructureParameter, WrittenTextReadsBackTheFittedValues) {
  // Oracle: the written text parsed again holds the set values exactly, and the parameters not
  // fitted are unchanged (G of a fitted E is written explicitly, so it does not follow E).
  Structure s = frame();
  const std::vector<StructureParameter> fitted = {
      parse_structure_parameter(s, "materials.alu.E"),
      parse_structure_parameter(s, "sections.bar.Iy"),
      parse_structure_parameter(s, "joints.j2.stiffness"),
      parse_structure_parameter(s, "springs[0].stiffness"),
      parse_structure_parameter(s, "masses[1].mass")};
  const std::vector<double> values = {7.123456789012345e10, 6.5e-9, 1.0 / 3.0, 412.5, 0.3125};
  for (std::size_t i = 0; i < fitted.size(); ++i) set_parameter_value(s, fitted[i], values[i]);
  const Structure back =
      parse_structure(structure_text_with_values(quell::testing::kParameterFrame, s, fitted));
  for (std::size_t i = 0; i < fitted.size(); ++i)
    EXPECT_EQ(parameter_value(back, fitted[i]), values[i]) << fitted[i].path;
  EXPECT_EQ(value(back, "materials.alu.G"), value(frame(), "materials.alu.G"));
  EXPECT_EQ(value(back, "sections.bar.A"), value(frame(), "sections.bar.A"));
  EXPECT_EQ(value(back, "sections.bar.J"), value(frame(), "sections.bar.J"));
  EXPECT_EQ(value(back, "masses[0].mass"), 0.5);
  const FeModel a = assemble(s), b = assemble(back);
  EXPECT_EQ((a.K - b.K).norm(), 0.0);
  EXPECT_EQ((a.M - b.M).norm(), 0.0);
}

TEST(StructureParameter, BadPathsNameWhatExists) {
  const Structure s = frame();
  auto message = [&](std::string_view path) {
    return thrown_message<InvalidArgument>([&] { parse_structure_parameter(s, path); });
  };
  EXPECT_THAT(message("material.alu.E"),
              HasSubstr("unknown kind 'material' (did you mean 'materials'?)"));
  EXPECT_THAT(message("materials.aluu.E"),
              HasSubstr("unknown material 'aluu' (did you mean 'alu'?)"));
  EXPECT_THAT(message("materials.alu.Y"), HasSubstr("unknown property 'Y' of a material"));
  EXPECT_THAT(message("sections.upper.Ix"), HasSubstr("did you mean"));
  EXPECT_THAT(message("springs[3].stiffness"),
              HasSubstr("index 3 outside the structure's 1 springs (springs[0] … springs[0])"));
  EXPECT_THAT(message("springs[x].stiffness"), HasSubstr("whole number INDEX"));
  EXPECT_THAT(message("masses.knee.mass"), HasSubstr("no lumped mass at 'knee'"));
  EXPECT_THAT(message("masses.nowhere.mass"), HasSubstr("parameter 'masses.nowhere.mass'"));
  EXPECT_THAT(message("masses[0].inertia_x"), HasSubstr("only the rotary inertia about z"));
  EXPECT_THAT(message("E"), HasSubstr("expected KIND.NAME.PROPERTY"));
}

TEST(StructureParameter, InadmissibleValuesAreRejected) {
  Structure s = frame();
  const StructureParameter E = parse_structure_parameter(s, "materials.steel.E");
  EXPECT_EQ(thrown_message<InvalidArgument>([&] { set_parameter_value(s, E, -1.0); }),
            "parameter 'materials.steel.E': must be > 0, got -1");
  EXPECT_THAT(thrown_message<InvalidArgument>([&] { set_parameter_value(s, E, 0.0); }),
              HasSubstr("must be > 0"));
  const StructureParameter m = parse_structure_parameter(s, "masses[0].mass");
  set_parameter_value(s, m, 0.0);
  EXPECT_EQ(parameter_value(s, m), 0.0);
  EXPECT_THAT(thrown_message<InvalidArgument>(
                  [&] { set_parameter_value(s, m, std::numeric_limits<double>::quiet_NaN()); }),
              HasSubstr("must be >= 0, got nan"));
}

TEST(StructureParameter, TimoshenkoLinksMakeSectionParametersNonAffine) {
  std::string text = quell::testing::kParameterFrame;
  text.replace(text.find("elements: 8}"), 12, "elements: 8, theory: timoshenko}");
  const Structure s = parse_structure(text);
  EXPECT_FALSE(is_affine(s, parse_structure_parameter(s, "sections.bar.Iy")));
  EXPECT_FALSE(is_affine(s, parse_structure_parameter(s, "materials.steel.E")));
  EXPECT_TRUE(is_affine(s, parse_structure_parameter(s, "materials.alu.E")));
  EXPECT_TRUE(is_affine(s, parse_structure_parameter(s, "joints.j2.stiffness")));
}

}  // namespace
}  // namespace quell::fem
