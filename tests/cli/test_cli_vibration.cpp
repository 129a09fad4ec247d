// End-to-end tests of `quell excite` and `quell transmissibility`: the Appendix F uniform noise
// and an ISO 8608 profile against their closed-form moments, the harmonic and random
// transmissibility of a base-excited SDOF oscillator against thesis eq. 2-6, the cantilever
// structure under base motion against Euler–Bernoulli, and bad input (exit 2, one line).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "cli_fixture.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The base-excited SDOF oscillator in quell's form (z = e − b: z̈ + 2ζωₙż + ωₙ²z = −a_b, base
// states ab_x, ab_v, absolute output e = z + x_b), fn = 5 Hz.
constexpr double kFn = 5.0;
std::string sdof_json(double zeta) {
  const double w = kTwoPi * kFn;
  std::ostringstream s;
  s.precision(17);
  s << R"({"A": [[0, 1, 0, 0], [)" << -w * w << ", " << -2 * zeta * w
    << R"(, 0, 0], [0, 0, 0, 1], [0, 0, 0, 0]], "B": [[0], [-1], [0], [1]],
  "C": [[1, 0, 1, 0]], "D": [[0]], "InputName": ["ab"], "OutputName": ["e"],
  "StateName": ["z", "z_dot", "ab_x", "ab_v"]})";
  return s.str();
}

// Thesis eq. 2-6.
double eq_2_6(double r, double zeta) {
  const double a = 2 * zeta * r;
  return std::sqrt((1 + a * a) / ((1 - r * r) * (1 - r * r) + a * a));
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST_F(CliTest, ExciteUniformIsAppendixFAndReproducible) {
  // Oracle: Appendix F, 100 Hz for 10 s in [−1, 1] cm: 1001 samples of rms 0.01/√3 (within 5
  // standard errors, √(4/45/N)·a²/(2·rms)); the same seed gives the same file.
  const CliResult run = quell("excite uniform --json -o u.csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["samples"], 1001);
  const double rms = j["rms"]["u"].get<double>(), a = 0.01;
  EXPECT_NEAR(rms, a / std::sqrt(3.0), 5.0 * std::sqrt(4.0 / 45.0 / 1001.0) * a * a / (2 * rms));
  EXPECT_EQ(read(dir_ / "u.csv").substr(0, 4), "t,u\n");
  ASSERT_EQ(quell("excite uniform -o again.csv").status, 0);
  EXPECT_EQ(read(dir_ / "u.csv"), read(dir_ / "again.csv"));
  ASSERT_EQ(quell("excite uniform --seed 2 -o other.csv").status, 0);
  EXPECT_NE(read(dir_ / "u.csv"), read(dir_ / "other.csv"));
}

TEST_F(CliTest, ExciteIso8608HasTheVarianceOfItsClass) {
  // Oracle: class C, 0.011…2.83 cycles/m: σ² = 256e-6·0.1²·(1/0.011 − 1/2.83) m², and the
  // profile's mean square equals it (Parseval on the DFT grid).
  const CliResult run =
      quell("excite iso8608 --class C --speed 10 --fs 200 --duration 60 --name zb --json -o r.csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  const double variance = 256e-6 * 0.01 * (1 / 0.011 - 1 / 2.83);
  EXPECT_NEAR(j["variance_m2"].get<double>() / variance, 1.0, 1e-14);
  EXPECT_NEAR(std::pow(j["rms"]["zb"].get<double>(), 2) / variance, 1.0, 1e-12);
  EXPECT_EQ(j["gd0_m3"], 256e-6);
}

TEST_F(CliTest, HarmonicTransmissibilityOfTheSdofIsEquation2_6) {
  // Oracle: eq. 2-6 on every curve point (1e-6, the issue's bound), and its peak at
  // r = √(√(1+8ζ²)−1)/(2ζ) with height T(r).
  constexpr double zeta = 0.05;
  file("sdof.json", sdof_json(zeta));
  const CliResult run = quell(
      "transmissibility sdof.json --base-input ab --output e --harmonic --points 500 -o td.csv "
      "--json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  const auto& f = j["curve"]["f_hz"];
  ASSERT_EQ(f.size(), 501u);  // 500 grid points and the peak
  for (std::size_t k = 0; k < f.size(); ++k)
    EXPECT_NEAR(j["curve"]["magnitude"][k].get<double>() / eq_2_6(f[k].get<double>() / kFn, zeta),
                1.0, 1e-6);
  ASSERT_EQ(j["peaks"].size(), 1u);
  const double r = std::sqrt(std::sqrt(1 + 8 * zeta * zeta) - 1) / (2 * zeta);
  EXPECT_NEAR(j["peaks"][0]["f_hz"].get<double>(), r * kFn, 1e-6);
  EXPECT_NEAR(j["peaks"][0]["magnitude"].get<double>(), eq_2_6(r, zeta), 1e-9);
  EXPECT_EQ(read(dir_ / "td.csv").substr(0, 18), "f_hz,magnitude,db\n");
}

TEST_F(CliTest, RandomTransmissibilityOfTheSdofPeaksAtTheResonance) {
  // Oracle: the closed-form peak of eq. 2-6 at r·fn = 4.99 Hz, within one Welch bin (fs/nfft),
  // from uniform base noise simulated by lsim; eq. 2-7 near 1 at low frequency (T(0) = 1).
  file("sdof.json", sdof_json(0.05));
  ASSERT_EQ(quell("excite uniform --fs 200 --duration 400 -o u.csv").status, 0);
  const CliResult run = quell(
      "transmissibility sdof.json --base-input ab --output e --random u.csv --window hann "
      "--nperseg 2000 --fmax 40 --min-prominence 10 --response y.csv -o td.csv --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["peaks"].size(), 1u) << j["peaks"].dump();
  EXPECT_NEAR(j["peaks"][0]["f_hz"].get<double>(), 4.99, 200.0 / 2048);
  // The band starts at --fmin 0.1: the first bin is 2·fs/nfft = 0.195 Hz, where T = 1.0015.
  EXPECT_NEAR(j["curve"]["f_hz"][0].get<double>(), 2 * 200.0 / 2048, 1e-12);
  EXPECT_NEAR(j["curve"]["td"][0].get<double>(), 1.0, 0.02);
  EXPECT_EQ(read(dir_ / "y.csv").substr(0, 6), "t,u,e\n");
  // A second path: the same record given as measured data (t, base, e) gives the same curve.
  const CliResult measured = quell(
      "transmissibility sdof.json --base-input ab --output e --random y.csv --measured "
      "--window hann --nperseg 2000 --fmax 40 --min-prominence 10 --json");
  ASSERT_EQ(measured.status, 0) << measured.err;
  const auto m = nlohmann::json::parse(measured.out);
  ASSERT_EQ(m["curve"]["td"].size(), j["curve"]["td"].size());
  for (std::size_t k = 0; k < m["curve"]["td"].size(); ++k)
    EXPECT_NEAR(m["curve"]["td"][k].get<double>(), j["curve"]["td"][k].get<double>(),
                1e-12 * j["curve"]["td"][k].get<double>());
  EXPECT_EQ(read(dir_ / "td.csv").substr(0, 33), "f_hz,td,td_db,h1,h1_db,coherence\n");
}

TEST_F(CliTest, CantileverUnderBaseMotionPeaksAtItsBendingModes) {
  // Oracle: Euler–Bernoulli, f₁ = 1.8751²/(2π)·√(EI/(ρAL⁴)) = 8.1537 Hz for the Table 3.1 beam and
  // f₂ = f₁·(4.6941/1.8751)² = 51.10 Hz, the only two bending modes in 0.1–100 Hz; with ζ = 5e-5
  // the peak heights are φΓ/(2ζ) (≈ 1.566·10⁴ for the first mode: above 80 dB).
  ASSERT_EQ(quell("ss '" + kSource +
                  "/examples/cantilever/structure.yaml' --inputs 'ab=base(uy)' --outputs tip:uy "
                  "-o plant.mat")
                .status,
            0);
  const CliResult run =
      quell("transmissibility plant.mat --base-input ab --output tip:uy --harmonic --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["peaks"].size(), 2u) << j["peaks"].dump();
  EXPECT_NEAR(j["peaks"][0]["f_hz"].get<double>(), 8.1537, 1e-3);
  EXPECT_NEAR(j["peaks"][1]["f_hz"].get<double>(), 51.10, 1e-2);
  EXPECT_GT(j["peaks"][0]["db"].get<double>(), 80.0);
}

TEST_F(CliTest, VibrationBadInputExitsTwoWithOneLine) {
  file("sdof.json", sdof_json(0.05));
  // A model whose input is a force: no base states.
  file("force.json", R"({"A": [[0, 1], [-100, -1]], "B": [[0], [1]], "C": [[1, 0]],
    "InputName": ["f"], "OutputName": ["y"]})");
  const std::pair<std::string, std::string> cases[] = {
      {"excite uniform --fs 0", "fs must be > 0"},
      {"excite white --fs -1", "fs must be > 0"},
      {"excite iso8608 --class Q", "unknown road class 'Q'"},
      {"excite iso8608 --speed 0", "speed must be > 0"},
      {"excite iso8608 --speed -2", "speed must be > 0"},
      {"excite iso8608 --speed 30", "exceeds the Nyquist frequency"},
      {"excite sweep --law cubic", "unknown law 'cubic'"},
      {"transmissibility sdof.json --base-input nope --output e", "no input named 'nope'"},
      {"transmissibility sdof.json --base-input ab --output nope", "no output named 'nope'"},
      {"transmissibility force.json --base-input f --output y", "'f' is not a base input"},
      {"transmissibility sdof.json --base-input ab --output e --fmin 10 --fmax 1",
       "0 < fmin < fmax"},
      {"transmissibility sdof.json --base-input ab --output e --random missing.csv", "missing.csv"},
  };
  for (const auto& [args, expected] : cases) {
    const CliResult run = quell(args + " -o out.csv");
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_THAT(run.err, HasSubstr(expected)) << args;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "out.csv")) << args;
  }
}

}  // namespace
}  // namespace quell
