// Tests of quell's UTF-8 validation (include/quell/base/utf8.hpp, RFC 3629) and of the messages
// that echo file content: they must be valid UTF-8 for programs that parse stderr.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <iconv.h>

#include <string>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"
#include "quell/io/model_file.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell {
namespace utf8_test {
namespace {

using ::testing::HasSubstr;

// Oracle (a second implementation): glibc's iconv, which refuses ill-formed UTF-8 with EILSEQ or
// EINVAL (a sequence cut at the end).
bool iconv_accepts(const std::string& text) {
  iconv_t cd = iconv_open("UTF-32LE", "UTF-8");
  std::string in = text;
  std::vector<char> out(4 * text.size() + 4);
  char* src = in.data();
  char* dst = out.data();
  std::size_t src_left = in.size(), dst_left = out.size();
  const std::size_t r = iconv(cd, &src, &src_left, &dst, &dst_left);
  iconv_close(cd);
  return r != static_cast<std::size_t>(-1) && src_left == 0;
}

// Byte sequences at the edges of RFC 3629's table: each is well-formed or not as iconv says.
TEST(Utf8, AgreesWithIconvOnTheEdgesOfTheTable) {
  const std::vector<std::string> cases = {"plain ASCII",
                                          "\xC3\xA9",
                                          "\xC3",
                                          "\xA9",
                                          "\xC0\xAF",
                                          "\xC1\xBF",
                                          "\xC2\x80",
                                          "\xDF\xBF",
                                          "\xE0\x9F\xBF",
                                          "\xE0\xA0\x80",
                                          "\xED\x9F\xBF",
                                          "\xED\xA0\x80",
                                          "\xEF\xBF\xBD",
                                          "\xEF\xBF",
                                          "\xF0\x8F\xBF\xBF",
                                          "\xF0\x90\x80\x80",
                                          "\xF4\x8F\xBF\xBF",
                                          "\xF4\x90\x80\x80",
                                          "\xF5\x80\x80\x80",
                                          "\xFF",
                                          "a\xC3\xA9"
                                          "b\xE2\x82\xAC",
                                          "\xE2\x82\xAC\xE2\x82"};
  for (const std::string& c : cases) {
    EXPECT_EQ(is_valid_utf8(c), iconv_accepts(c)) << "bytes of length " << c.size();
    EXPECT_TRUE(iconv_accepts(valid_utf8(c)));
    if (iconv_accepts(c)) {
      EXPECT_EQ(valid_utf8(c), c);
    }
  }
}

// Oracle (by hand): each byte that starts no well-formed sequence becomes U+FFFD.
TEST(Utf8, ReplacesEachBadByteByTheReplacementCharacter) {
  EXPECT_EQ(valid_utf8("caf\xC3"), "caf\xEF\xBF\xBD");
  EXPECT_EQ(valid_utf8("\xC3\xA9t\xE9"), "\xC3\xA9t\xEF\xBF\xBD");
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");
}

// The bug of issue 24: nlohmann's "last read" echo of a corrupted model file with an "é" in it
// ended inside the character. Oracle: iconv accepts the message, which still names the place.
TEST(Utf8, JsonSyntaxErrorEchoIsValidUtf8) {
  const testing::TempDir dir;
  for (const std::string text :
       {"{\"A\": [1, \xC3\xA9]}", "{\"A\": [1, \xC3", "{\"A\": \"\xC3\"}"}) {
    try {
      read_model(dir.write("bad.json", text));
      FAIL() << "expected FileError";
    } catch (const FileError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.json:1:"));
      EXPECT_THAT(e.what(), HasSubstr("JSON syntax error"));
      EXPECT_TRUE(iconv_accepts(e.what())) << e.what();
    }
  }
}

}  // namespace
}  // namespace utf8_test
}  // namespace quell
