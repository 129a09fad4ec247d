// End-to-end test of `quell norm --hinf` on the 200-state modal model of issue 16, on which SLICOT
// AB13DD fails ("the QR/QZ algorithm did not converge") and GNU Octave's norm(g, inf) too.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "quell/io/model_file.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace {

// Oracle: the long-double frequency sweep of tests/analysis/test_modal_hinf_norm.cpp
// (Issue200StatesMatchesLongDoubleSweep, same model): 66011.9222673554 at 15.07154 rad/s, to the
// sweep's 1e-13; the norm is a refined peak, exact to the rounding of G there (≈ ε/ζ = 4e-12).
TEST_F(CliTest, NormHinfOfTheIssue200StateModalModel) {
  const StateSpace sys = testing::random_modal_model(100, 5e-5, 5.0, 5000.0, 3, 1, 16);
  write_model(sys, dir_ / "modal200.mat");
  const CliResult run = quell("norm modal200.mat --hinf --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_NEAR(r["hinf"].get<double>() / 66011.9222673554, 1.0, 1e-11);
  EXPECT_NEAR(r["peak_rad_s"].get<double>() / 15.07154, 1.0, 1e-6);
  EXPECT_EQ(r["method"], "modal_grid");
  EXPECT_LE(r["upper_bound"].get<double>(), r["hinf"].get<double>() * (1 + 1e-9) * (1 + 1e-15));
}

}  // namespace
}  // namespace quell
