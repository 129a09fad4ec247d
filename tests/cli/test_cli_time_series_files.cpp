// End-to-end tests of the time series formats (.csv, .npy, .mat) of `quell sim`, `filter`,
// `excite` and `transient`. Oracles: the closed-form step response of a lightly damped mode
// (zoh, exact at the samples), the same run through CSV (bit for bit: the three formats hold the
// same doubles), the NumPy format's bytes for the .npy input, and the bad-input contract (exit 2,
// one line naming the file).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "cli_fixture.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/npy.hpp"
#include "quell/io/time_series_file.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// ω²/(s² + 2ζωs + ω²) with ω = 10, ζ = 0.02, and a unit step on 0 .. 2 s, dt = 0.01.
constexpr const char* kMode = R"({"A": [[0, 1], [-100, -0.4]], "B": [0, 100], "C": [1, 0]})";
// Double rounding of the propagation over 200 steps of a mode with |λ| = 10.
constexpr double kExactTol = 1e-10;

TimeSeries unit_step() {
  const Vector t = Vector::LinSpaced(201, 0.0, 2.0);
  return TimeSeries(t, Matrix::Ones(201, 1), std::vector<std::string>{"force"});
}

double step_response(double t) {
  const double zeta = 0.02, w = 10.0, wd = w * std::sqrt(1 - zeta * zeta);
  return 1 - std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
}

bool same_bits(const Matrix& a, const Matrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * std::size_t(a.size())) == 0;
}

TEST_F(CliTest, SimReadsAndWritesEachFormatAlike) {
  file("mode.json", kMode);
  write_csv(dir_ / "u.csv", unit_step());
  Matrix table(201, 2);
  table << unit_step().t(), unit_step().values();
  write_npy(dir_ / "u.npy", table);
  write_time_series(dir_ / "u.mat", unit_step());
  ASSERT_EQ(quell("sim mode.json --input u.csv -o y.csv").status, 0);
  const TimeSeries reference = read_csv(dir_ / "y.csv");
  for (Eigen::Index k = 0; k < reference.samples(); ++k)
    EXPECT_NEAR(reference.values()(k, 0), step_response(reference.t()(k)), kExactTol);
  for (const std::string in : {"u.csv", "u.npy", "u.mat"})
    for (const std::string out : {"y.npy", "y.mat", "y2.csv"}) {
      const CliResult run = quell("sim mode.json --input " + in + " -o " + out);
      ASSERT_EQ(run.status, 0) << in << " → " << out << ": " << run.err;
      const TimeSeries y = read_time_series(dir_ / out);
      EXPECT_TRUE(same_bits(y.t(), reference.t())) << in << " → " << out;
      EXPECT_TRUE(same_bits(y.values(), reference.values())) << in << " → " << out;
    }
  EXPECT_EQ(read_time_series(dir_ / "y.mat").names(), std::vector<std::string>{"y1"});
  // The .mat layout for MATLAB: `data` with t first.
  EXPECT_TRUE(same_bits(read_matrices(dir_ / "y.mat").at("data").value.col(0), reference.t()));
}

TEST_F(CliTest, FilterAndExciteWriteBinaryTimeSeries) {
  ASSERT_EQ(quell("excite white --fs 1000 --duration 0.5 --seed 3 -o w.npy").status, 0);
  ASSERT_EQ(quell("excite white --fs 1000 --duration 0.5 --seed 3 -o w.csv").status, 0);
  const TimeSeries from_npy = read_time_series(dir_ / "w.npy");
  const TimeSeries from_csv = read_csv(dir_ / "w.csv");
  EXPECT_TRUE(same_bits(from_npy.values(), from_csv.values()));
  // A two-tap moving average of the .npy signal, written as .mat: y[k] = (x[k] + x[k−1]) / 2.
  const CliResult run = quell("filter w.npy --b 0.5,0.5 -o f.mat");
  ASSERT_EQ(run.status, 0) << run.err;
  const TimeSeries filtered = read_time_series(dir_ / "f.mat");
  const Vector& x = from_npy.values().col(0);
  for (Eigen::Index k = 1; k < x.size(); ++k)
    EXPECT_DOUBLE_EQ(filtered.values()(k, 0), 0.5 * x(k) + 0.5 * x(k - 1));
}

TEST_F(CliTest, BadBinaryInputsExitTwoNamingTheFile) {
  file("mode.json", kMode);
  // A .npy of float32: the header says '<f4'.
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), }";
  header.append(128 - 10 - header.size() - 1, ' ');
  header += '\n';
  file("u32.npy", std::string("\x93NUMPY\x01\x00", 8) + char(header.size()) + '\0' + header +
                      std::string(16, '\0'));
  CliResult run = quell("sim mode.json --input u32.npy -o y.csv");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("u32.npy: .npy header: 'descr' is '<f4', expected '<f8'"));
  // A .npy whose shape asks for more data than the file holds.
  write_npy(dir_ / "u.npy", Matrix::Zero(4, 2));
  const auto size = std::filesystem::file_size(dir_ / "u.npy");
  std::filesystem::resize_file(dir_ / "u.npy", size - 8);
  run = quell("sim mode.json --input u.npy -o y.csv");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("u.npy: .npy data: 'shape' (4, 2) needs 64 bytes, the file "
                                 "holds 56 after the header"));
  // Three columns for a one-input model.
  write_npy(dir_ / "wide.npy", (Matrix(2, 3) << 0, 1, 2, 1, 1, 2).finished());
  run = quell("sim mode.json --input wide.npy -o y.csv");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("wide.npy: the model has 1 inputs, the input file has 2 columns"));
  // A .mat without `data`.
  write_matrices(dir_ / "u.mat", {{"u", Matrix::Ones(2, 2)}});
  run = quell("sim mode.json --input u.mat -o y.csv");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("u.mat: missing variable 'data'"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "y.csv"));
}

}  // namespace
}  // namespace quell
