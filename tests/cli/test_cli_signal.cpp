// End-to-end tests of `quell welch`, `tfestimate`, `fft`, `fir`, `filter` and `filtfilt`.
// Oracles: closed forms (the power A²/2 of a sine over whole periods, its amplitude on an FFT
// bin, the 3-tap windowed ideal lowpass, a two-tap moving average, the unit DC gain of a
// normalized lowpass, the transfer function 2 of y = 2x) and the bad-input contract (exit 2, one
// line naming the input).
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "cli_fixture.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// t, x = A sin(2π·5t), y = 2x at fs = 100 Hz for 10 s: 20 samples per period.
std::string sine_csv(int samples = 1000) {
  std::string csv = "t,x,y\n";
  for (int k = 0; k < samples; ++k) {
    const double t = k / 100.0;
    const double x = 1.5 * std::sin(2 * std::numbers::pi * 5.0 * t);
    csv += fmt::format("{:.17g},{:.17g},{:.17g}\n", t, x, 2 * x);
  }
  return csv;
}

double integral(const nlohmann::json& f, const nlohmann::json& psd) {
  double sum = 0.0;
  for (const auto& p : psd) sum += p.get<double>();
  return sum * (f[1].get<double>() - f[0].get<double>());
}

TEST_F(CliTest, WelchGivesOnePsdPerColumnIntegratingToThePower) {
  file("s.csv", sine_csv());
  const CliResult run =
      quell("welch s.csv --fs 100 --window rect --nperseg 200 --nfft 200 --json -o psd.csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  ASSERT_EQ(r["psd"].size(), 2u);  // x and y; the t column is not a signal
  EXPECT_EQ(r["f"].size(), 101u);
  EXPECT_NEAR(integral(r["f"], r["psd"][0]), 1.5 * 1.5 / 2, 1e-12);
  EXPECT_NEAR(integral(r["f"], r["psd"][1]), 4 * 1.5 * 1.5 / 2, 1e-12);
  std::ifstream csv(dir_ / "psd.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "f,x,y");
}

TEST_F(CliTest, TfestimateOfAGainIsTheGainWithUnitCoherence) {
  file("s.csv", sine_csv());
  std::string in = "t,u\n", out = "t,v\n";
  for (int k = 0; k < 1000; ++k) {
    const double u = std::sin(0.37 * k) + std::cos(1.9 * (k * k % 17));  // broadband, deterministic
    in += fmt::format("{},{:.17g}\n", k, u);
    out += fmt::format("{},{:.17g}\n", k, 2 * u);
  }
  file("u.csv", in);
  file("v.csv", out);
  const CliResult run = quell("tfestimate u.csv v.csv --fs 10 --nperseg 128 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  for (const auto& re : r["re"][0]) EXPECT_NEAR(re.get<double>(), 2.0, 1e-12);
  for (const auto& c : r["coherence"][0]) EXPECT_NEAR(c.get<double>(), 1.0, 1e-12);
}

TEST_F(CliTest, FftFindsTheSineAtItsFrequencyAndAmplitude) {
  file("s.csv", sine_csv());
  const CliResult run = quell("fft s.csv --fs 100 --peaks 1 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  ASSERT_EQ(r["peaks"].size(), 2u);
  EXPECT_NEAR(r["peaks"][0][0]["frequency"].get<double>(), 5.0, 1e-12);
  EXPECT_NEAR(r["peaks"][0][0]["amplitude"].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(r["peaks"][1][0]["amplitude"].get<double>(), 3.0, 1e-12);
}

TEST_F(CliTest, FirOfOrderTwoIsTheScaledWindowedIdealLowpass) {
  // Ideal lowpass at half Nyquist: h(k) = ½ sinc(½(k − 1)) = [1/π, ½, 1/π], scaled to DC gain 1.
  const CliResult run = quell("fir --order 2 --cutoff 0.5 --type low --window rect --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto b = nlohmann::json::parse(run.out)["b"];
  const double sum = 0.5 + 2 / std::numbers::pi;
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b[0].get<double>(), 1 / std::numbers::pi / sum, 1e-15);
  EXPECT_NEAR(b[1].get<double>(), 0.5 / sum, 1e-15);
  const CliResult odd = quell("fir --order 5 --cutoff 0.3 --type high --json");
  ASSERT_EQ(odd.status, 0) << odd.err;
  EXPECT_EQ(nlohmann::json::parse(odd.out)["b"].size(), 7u);
  EXPECT_THAT(odd.err, HasSubstr("incremented to 6"));
}

TEST_F(CliTest, FilterIsAMovingAverageAndFiltfiltKeepsAConstant) {
  file("x.csv", "t,x\n0,1\n1,3\n2,5\n3,7\n4,9\n5,11\n6,13\n");
  const CliResult run = quell("filter x.csv --b 0.5,0.5 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto y = nlohmann::json::parse(run.out)["x"];
  EXPECT_DOUBLE_EQ(y[0].get<double>(), 0.5);  // from rest
  EXPECT_DOUBLE_EQ(y[3].get<double>(), 6.0);
  file("c.csv", "t,c\n0,2\n1,2\n2,2\n3,2\n4,2\n5,2\n6,2\n7,2\n");
  const CliResult zero_phase = quell("filtfilt c.csv --b 0.2 --a 1,-0.8 -o y.csv --json");
  ASSERT_EQ(zero_phase.status, 0) << zero_phase.err;
  const nlohmann::json filtered = nlohmann::json::parse(zero_phase.out);
  for (const auto& v : filtered["c"])
    EXPECT_NEAR(v.get<double>(), 2.0, 1e-14);  // DC gain 0.2/(1 − 0.8) = 1 from steady state
  EXPECT_TRUE(fs::exists(dir_ / "y.csv"));
}

TEST_F(CliTest, SignalCommandsRejectBadInputWithOneLine) {
  file("s.csv", sine_csv(100));
  file("empty.csv", "");
  file("ragged.csv", "t,x\n0,1\n1\n");
  const std::pair<std::string, std::string> cases[] = {
      {"welch s.csv --fs 0", "fs"},
      {"welch s.csv --fs -5", "fs"},
      {"welch s.csv --fs 100 --nperseg 101", "nperseg"},
      {"welch s.csv --fs 100 --nperseg 50 --noverlap 50", "noverlap"},
      {"welch empty.csv --fs 100", "empty.csv"},
      {"welch ragged.csv --fs 100", "ragged.csv"},
      {"welch s.csv --fs 100 --window kaiser", "window"},
      {"welch s.csv --fs 100 --detrend quadratic", "--detrend"},
      {"fft s.csv --fs 0", "fs"},
      {"fir --order 10 --cutoff 1.2", "cutoff"},
      {"fir --order 10 --cutoff 0", "cutoff"},
      {"fir --order 10 --cutoff 0.5,0.3 --type bandpass", "increasing"},
      {"fir --order 10 --cutoff 0.3 --type lowish", "fir type"},
      {"filtfilt s.csv --b 1,1,1,1 --a 0,1", "a(0)"},
  };
  for (const auto& [args, needle] : cases) {
    SCOPED_TRACE(args);
    const CliResult run = quell(args);
    EXPECT_EQ(run.status, 2);
    EXPECT_THAT(run.err, HasSubstr(needle));
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
  }
}

}  // namespace
}  // namespace quell
