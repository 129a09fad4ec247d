// The FRF table of quell fitfrf as vector fitting's samples (frequency_response_table). Oracle:
// the table's own numbers — each sample is NAME_re + j NAME_im of its row, the band [fmin, fmax]
// keeps exactly the rows inside it, and the default outputs are the names with both parts.
#include <gtest/gtest.h>

#include "quell/base/error.hpp"
#include "quell/identification/frequency_response_table.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using testing::thrown_message;

// f = 1, 2, 3, 4 Hz; tip (re, im, coherence), base (re, im) and a lone base2_re.
TimeSeries frf_table() {
  Vector f(4);
  f << 1, 2, 3, 4;
  Matrix values(4, 6);
  for (Eigen::Index k = 0; k < 4; ++k)
    values.row(k) << 10.0 + double(k), -1.0 - double(k), 0.99, 0.5 * double(k), 2.0, 7.0;
  return TimeSeries(f, values,
                    std::vector<std::string>{"tip_re", "tip_im", "tip_coherence", "base_re",
                                             "base_im", "base2_re"});
}

TEST(FrequencyResponseTable, SamplesAreTheRealAndImaginaryColumnsOfEachRow) {
  const FrequencyResponseTable frf = frequency_response_table(frf_table(), {});
  EXPECT_EQ(frf.outputs, (std::vector<std::string>{"tip", "base"}));
  ASSERT_EQ(frf.f.size(), 4);
  ASSERT_EQ(frf.response.size(), 4u);
  for (Eigen::Index k = 0; k < 4; ++k) {
    EXPECT_EQ(frf.f(k), double(k + 1));
    ASSERT_EQ(frf.response[std::size_t(k)].rows(), 2);
    EXPECT_EQ(frf.response[std::size_t(k)](0), Complex(10.0 + double(k), -1.0 - double(k)));
    EXPECT_EQ(frf.response[std::size_t(k)](1), Complex(0.5 * double(k), 2.0));
  }
}

TEST(FrequencyResponseTable, TheBandKeepsTheRowsInsideIt) {
  const FrequencyResponseTable frf = frequency_response_table(frf_table(), {"base"}, 2.0, 3.5);
  ASSERT_EQ(frf.f.size(), 2);
  EXPECT_EQ(frf.f(0), 2.0);
  EXPECT_EQ(frf.f(1), 3.0);
  EXPECT_EQ(frf.response[1](0), Complex(1.0, 2.0));
}

TEST(FrequencyResponseTable, BadTablesAreOneClearMessage) {
  EXPECT_EQ(thrown_message<InvalidArgument>(
                [] { frequency_response_table(frf_table(), {"base2"}, 0.0, 10.0, "frf.csv"); }),
            "frf.csv: no column 'base2_im' (the columns are: f, tip_re, tip_im, tip_coherence, "
            "base_re, base_im, base2_re)");
  EXPECT_EQ(thrown_message<InvalidArgument>([] {
              frequency_response_table(
                  TimeSeries(Vector::Ones(1), Matrix::Ones(1, 1), std::vector<std::string>{"y"}),
                  {}, 0.0, 10.0, "frf.csv");
            }),
            "frf.csv: no NAME_re, NAME_im columns (the columns are: f, y)");
  EXPECT_EQ(thrown_message<InvalidArgument>(
                [] { frequency_response_table(frf_table(), {}, 5.0, 5.0, "frf.csv"); }),
            "frf.csv: the lowest frequency 5 Hz must be below the highest 5 Hz");
}

}  // namespace
}  // namespace quell
