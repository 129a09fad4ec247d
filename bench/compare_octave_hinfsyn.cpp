// The quell side of bench/compare_octave_hinfsyn.sh: quell::hinfsyn(P, nmeas, ncon, gamma_tol =
// 1e-3) on generalized plants the script wrote (quell augw), once each; prints one JSON object
// per plant: seconds, γ, the closed-loop H∞ norm on the unshifted plant, the shift and the largest
// closed-loop real part, or the error message.
// Usage: compare_octave_hinfsyn P.mat:NMEAS:NCON...
#include <fmt/core.h>

#include <chrono>
#include <string>

#include "quell/base/error.hpp"
#include "quell/base/heap.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/io/model_file.hpp"

namespace {

void run_hinfsyn(const std::string& spec) {
  const std::size_t first = spec.find(':'), second = spec.rfind(':');
  const std::string file = spec.substr(0, first);
  const std::string name = file.substr(file.find_last_of('/') + 1);
  const Eigen::Index nmeas = std::stol(spec.substr(first + 1, second - first - 1));
  const Eigen::Index ncon = std::stol(spec.substr(second + 1));
  try {
    const quell::StateSpace P = quell::read_model(file);
    const auto start = std::chrono::steady_clock::now();
    const quell::HinfResult r = quell::hinfsyn(P, nmeas, ncon, {.gamma_tol = 1e-3});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print(
        "{{\"case\": \"{}\", \"seconds\": {:.6g}, \"gamma\": {:.8g}, \"closed_loop_hinf\": {}, "
        "\"shift\": {:.3g}, \"max_real\": {:.6g}, \"iterations\": {}}}\n",
        name, seconds, r.gamma,
        r.closed_loop_hinf ? fmt::format("{:.8g}", *r.closed_loop_hinf) : std::string("null"),
        r.shift_used, r.closed_loop_poles.real().maxCoeff(), r.iterations);
  } catch (const quell::Error& e) {
    fmt::print("{{\"case\": \"{}\", \"error\": \"{}\"}}\n", name, e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  quell::keep_freed_memory();
  if (argc < 2) {
    fmt::print(stderr, "usage: compare_octave_hinfsyn P.mat:NMEAS:NCON...\n");
    return 2;
  }
  for (int k = 1; k < argc; ++k) run_hinfsyn(argv[k]);
  return 0;
}
