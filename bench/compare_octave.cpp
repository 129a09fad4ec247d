// The quell side of bench/compare_octave.sh: times the operations that the script also times in
// GNU Octave's control package, on the same model files, and prints the seconds as JSON.
// Usage: compare_octave LSIM_MODEL BODE_MODEL HINF_MODEL HINF200_MODEL
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <vector>

#include "median_time.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/base/heap.hpp"
#include "quell/io/model_file.hpp"
#include "quell/simulation/time_response.hpp"

int main(int argc, char** argv) {
  quell::keep_freed_memory();
  if (argc != 5) {
    fmt::print(stderr, "usage: compare_octave LSIM_MODEL BODE_MODEL HINF_MODEL HINF200_MODEL\n");
    return 2;
  }
  const quell::StateSpace lsim_model = quell::read_model(argv[1]);
  const quell::StateSpace bode_model = quell::read_model(argv[2]);
  const quell::StateSpace hinf_model = quell::read_model(argv[3]);
  const quell::StateSpace hinf200_model = quell::read_model(argv[4]);

  // The same input as the Octave side: u_j(t_k) = sin(2π (j+1) t_k) at dt = 1e-4 s, 10⁶ samples.
  constexpr Eigen::Index kSamples = 1000000;
  constexpr double kDt = 1e-4;
  const quell::Vector t = quell::Vector::LinSpaced(kSamples, 0.0, kDt * (kSamples - 1));
  quell::Matrix u(kSamples, lsim_model.nu());
  for (Eigen::Index j = 0; j < u.cols(); ++j)
    u.col(j) = (2.0 * M_PI * static_cast<double>(j + 1) * t.array()).sin();
  const quell::Vector w = quell::logspace_frequencies(1.0, 1e5, 1000);

  double checksum = 0.0;  // keeps the work observable
  // Octave's lsim always holds the input first-order (foh): compare like with like.
  quell::LsimOptions foh;
  foh.hold = quell::InputHold::foh;
  const double lsim_s = quell::bench::median_seconds(
      3, [&] { checksum += quell::lsim(lsim_model, u, t, foh).y.sum(); });
  const double bode_s = quell::bench::median_seconds(
      5, [&] { checksum += quell::bode(bode_model, w).magnitude_db.sum(); });
  const double hinf_s =
      quell::bench::median_seconds(5, [&] { checksum += quell::norm_hinf(hinf_model).value; });
  const double hinf200_s =
      quell::bench::median_seconds(5, [&] { checksum += quell::norm_hinf(hinf200_model).value; });
  fmt::print(
      "{{\"lsim\": {:.6g}, \"bode\": {:.6g}, \"hinf\": {:.6g}, \"hinf200\": {:.6g}, "
      "\"checksum\": {:.6g}}}\n",
      lsim_s, bode_s, hinf_s, hinf200_s, checksum);
  return 0;
}
