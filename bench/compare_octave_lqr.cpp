// The quell side of bench/compare_octave_lqr.sh: quell::lqr with Q = q·CᵀC, R = 1 on the model
// files the script wrote with Octave (q = 1e6) and on the thesis cantilever (q = 1, 1e3, 1e6,
// 1e7), once each; prints one JSON object per solve: the seconds and the largest closed-loop
// real part, or the error message.
// Usage: compare_octave_lqr MODEL.mat... cantilever.json
#include <fmt/core.h>

#include <chrono>
#include <string>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/base/heap.hpp"
#include "quell/control/lqr.hpp"
#include "quell/io/model_file.hpp"

namespace {

void run_lqr(const std::string& name, const quell::StateSpace& sys, double q) {
  const quell::Matrix Q = q * sys.C().transpose() * sys.C();
  try {
    const auto start = std::chrono::steady_clock::now();
    const quell::LqrResult result = quell::lqr(sys, Q, quell::Matrix::Identity(1, 1));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print(
        "{{\"case\": \"{}\", \"q\": {:g}, \"seconds\": {:.6g}, \"max_real\": {:.6g}, "
        "\"residual\": {:.3g}}}\n",
        name, q, seconds, result.poles.real().maxCoeff(), result.residual);
  } catch (const quell::Error& e) {
    fmt::print("{{\"case\": \"{}\", \"q\": {:g}, \"error\": \"{}\"}}\n", name, q, e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  quell::keep_freed_memory();
  if (argc < 2) {
    fmt::print(stderr, "usage: compare_octave_lqr MODEL.mat... cantilever.json\n");
    return 2;
  }
  for (int k = 1; k < argc; ++k) {
    const std::string file = argv[k];
    const std::string name = file.substr(file.find_last_of('/') + 1);
    const quell::StateSpace sys = quell::read_model(file);
    if (name == "cantilever.json")
      for (const double q : {1.0, 1e3, 1e6, 1e7}) run_lqr(name, sys, q);
    else
      run_lqr(name, sys, 1e6);
  }
  return 0;
}
