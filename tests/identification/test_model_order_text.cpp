// quell::parse_model_order and parse_model_order_range, the text of `quell ident --order` and
// `quell modes --orders`. Oracle: the numbers as written, the bounds of the documented grammar
// (1 <= MIN < MAX, the largest Eigen::Index), and each documented error message.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "quell/base/error.hpp"
#include "quell/identification/model_order_text.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using testing::thrown_message;

constexpr Eigen::Index kLargest = std::numeric_limits<Eigen::Index>::max();

std::string order_message(const std::string& text) {
  return thrown_message<InvalidArgument>([&] { parse_model_order(text); });
}

std::string range_message(const std::string& text) {
  return thrown_message<InvalidArgument>([&] { parse_model_order_range(text); });
}

TEST(ModelOrderText, AnOrderOrAuto) {
  EXPECT_EQ(parse_model_order("auto"), 0);
  EXPECT_EQ(parse_model_order("1"), 1);
  EXPECT_EQ(parse_model_order("12"), 12);
  EXPECT_EQ(parse_model_order(std::to_string(kLargest)), kLargest);
}

TEST(ModelOrderText, RefusesWhatIsNotAPositiveOrder) {
  for (const std::string text :
       {"0", "-3", "+3", " 3", "3 ", "2.5", "four", "", "Auto", "9223372036854775808"})
    EXPECT_EQ(order_message(text),
              "--order: expected a positive number of states or auto, got '" + text + "'");
  EXPECT_EQ(order_message("\xE2\x82"), "--order: not UTF-8 text");
}

TEST(ModelOrderText, ARange) {
  const ModelOrderRange r = parse_model_order_range("2:30");
  EXPECT_EQ(r.min, 2);
  EXPECT_EQ(r.max, 30);
  const ModelOrderRange smallest = parse_model_order_range("1:2");
  EXPECT_EQ(smallest.min, 1);
  EXPECT_EQ(smallest.max, 2);
  EXPECT_EQ(parse_model_order_range("1:" + std::to_string(kLargest)).max, kLargest);
}

TEST(ModelOrderText, RefusesARangeOutsideTheGrammar) {
  for (const std::string text :
       {"5:3", "4:4", "0:4", "2", "2:", ":30", "2:30:40", "2-30", "-2:30", "2 :30", "a:b", ""})
    EXPECT_EQ(range_message(text),
              "--orders: expected MIN:MAX with 1 <= MIN < MAX, got '" + text + "'");
  EXPECT_EQ(range_message("2:\xC0"), "--orders: not UTF-8 text");
}

}  // namespace
}  // namespace quell
