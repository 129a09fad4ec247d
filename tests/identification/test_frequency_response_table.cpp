// The FRF table of quell fitfrf as vector fitting's samples (frequency_response_table). Oracle:
// the table's own numbers — each sample is NAME_re + j NAME_im of its row at ω = 2π f, the band
// [fmin, fmax] keeps exactly the rows inside it, and the default outputs are the names of the
// NAME_re columns.
#include <gtest/gtest.h>

#include <numbers>

#include "quell/base/error.hpp"
#include "quell/identification/frequency_response_table.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using testing::thrown_message;

// f = 1, 2, 3, 4 Hz; tip (re, im, coherence), base (re, im), and with `lone` a base2_re alone.
TimeSeries frf_table(bool lone = false) {
  Vector f(4);
  f << 1, 2, 3, 4;
  Matrix values(4, lone ? 6 : 5);
  for (Eigen::Index k = 0; k < 4; ++k) {
    values.row(k).head(5) << 10.0 + double(k), -1.0 - double(k), 0.99, 0.5 * double(k), 2.0;
    if (lone) values(k, 5) = 7.0;
  }
  std::vector<std::string> names{"tip_re", "tip_im", "tip_coherence", "base_re", "base_im"};
  if (lone) names.push_back("base2_re");
  return TimeSeries(f, values, names);
}

MeasuredFrequencyResponse table_of(const TimeSeries& t, std::vector<std::string> outputs,
                                   double fmin = 0.0, double fmax = 10.0) {
  return frequency_response_table(t, std::move(outputs), fmin, fmax, "outputs", "frf.csv");
}

TEST(FrequencyResponseTable, SamplesAreTheRealAndImaginaryColumnsOfEachRow) {
  const MeasuredFrequencyResponse frf = table_of(frf_table(), {});
  EXPECT_EQ(frf.outputs, (std::vector<std::string>{"tip", "base"}));
  ASSERT_EQ(frf.w.size(), 4);
  ASSERT_EQ(frf.response.size(), 4u);
  for (Eigen::Index k = 0; k < 4; ++k) {
    EXPECT_EQ(frf.w(k), 2 * std::numbers::pi * double(k + 1));
    ASSERT_EQ(frf.response[std::size_t(k)].rows(), 2);
    EXPECT_EQ(frf.response[std::size_t(k)](0), Complex(10.0 + double(k), -1.0 - double(k)));
    EXPECT_EQ(frf.response[std::size_t(k)](1), Complex(0.5 * double(k), 2.0));
  }
}

TEST(FrequencyResponseTable, TheBandKeepsTheRowsInsideIt) {
  const MeasuredFrequencyResponse frf = table_of(frf_table(), {"base"}, 2.0, 3.5);
  ASSERT_EQ(frf.w.size(), 2);
  EXPECT_EQ(frf.w(0), 2 * std::numbers::pi * 2.0);
  EXPECT_EQ(frf.w(1), 2 * std::numbers::pi * 3.0);
  EXPECT_EQ(frf.response[1](0), Complex(1.0, 2.0));
}

TEST(FrequencyResponseTable, BadTablesAreOneClearMessage) {
  EXPECT_NE(thrown_message<InvalidArgument>([] {
              table_of(frf_table(true), {});
            }).find("frf.csv: outputs names 'base2_im', which is not a column"),
            std::string::npos);
  EXPECT_EQ(thrown_message<InvalidArgument>([] {
              table_of(
                  TimeSeries(Vector::Ones(1), Matrix::Ones(1, 1), std::vector<std::string>{"y"}),
                  {});
            }),
            "frf.csv: no NAME_re, NAME_im columns (the columns are: f, y)");
  EXPECT_EQ(thrown_message<InvalidArgument>([] { table_of(frf_table(), {}, 5.0, 5.0); }),
            "frf.csv: the band's lower end 5 Hz must be below its upper end 5 Hz");
}

}  // namespace
}  // namespace quell
