// quell::parse_yaml and YamlReader::required on the inputs the fuzzers found (fuzz/README.md).
// Oracle: the documented messages, with the line and column counted by hand in each text.
#include <gtest/gtest.h>

#include <string>

#include "quell/base/error.hpp"
#include "quell/yaml/yaml_reader.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using testing::thrown_message;

TEST(ParseYaml, RefusesTextThatIsNotUtf8AtItsFirstBadByte) {
  const YamlReader r("f.yaml");
  // Line 2, column 10: "output: a" is 9 characters; an "é" (C3 A9) before it is one.
  EXPECT_EQ(thrown_message<FileError>([&] { parse_yaml("name: é\noutput: a\xC0", r); }),
            "f.yaml:2:10: yaml: byte 0xC0 is not UTF-8 text");
  // A lead byte cut off by the end of the text.
  EXPECT_EQ(thrown_message<FileError>([&] { parse_yaml("a: \xE2\x82", r); }),
            "f.yaml:1:4: yaml: byte 0xE2 is not UTF-8 text");
  EXPECT_EQ(parse_yaml("name: é", r)["name"].Scalar(), "é");
}

TEST(YamlReaderRequired, AScalarWhereAMapIsExpectedNamesTheField) {
  const YamlReader r("case.yaml");
  const YAML::Node root = parse_yaml("controller: a line of text\n", r);
  EXPECT_EQ(
      thrown_message<FileError>([&] { r.required(root["controller"], "type", "controller"); }),
      "case.yaml:1:13: controller: expected a map with the key 'type', found a scalar");
  EXPECT_EQ(thrown_message<FileError>([&] { r.required(root, "model", ""); }),
            "case.yaml:1:1: : missing key 'model'");
}

}  // namespace
}  // namespace quell
