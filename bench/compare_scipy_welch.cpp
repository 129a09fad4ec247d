// The quell side of bench/compare_scipy_welch.sh: writes N seeded Gaussian samples to
// OUTDIR/x.f64 (raw little-endian doubles, so SciPy reads exactly the same signal), times
// quell::welch with scipy.signal.welch's defaults for nperseg = 1024 (periodic Hann, noverlap 512,
// nfft 1024, mean removal, one-sided density) as the best of 3 runs, writes the PSD to
// OUTDIR/psd.f64 and prints one JSON object.
// Usage: compare_scipy_welch N OUTDIR
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <random>
#include <string>

#include "quell/base/heap.hpp"
#include "quell/signal/welch.hpp"

namespace {

void write_doubles(const std::string& path, const Eigen::VectorXd& v) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(sizeof(double) * static_cast<std::size_t>(v.size())));
}

}  // namespace

int main(int argc, char** argv) {
  quell::keep_freed_memory();
  if (argc != 3) {
    fmt::print(stderr, "usage: compare_scipy_welch N OUTDIR\n");
    return 2;
  }
  const Eigen::Index n = std::stol(argv[1]);
  const std::string dir = argv[2];
  std::mt19937_64 rng(20261213);
  std::normal_distribution<double> normal;
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k) x(k) = normal(rng);
  write_doubles(dir + "/x.f64", x);
  const quell::WelchOptions options{.fs = 1000.0,
                                    .window = quell::WindowType::hann,
                                    .symmetry = quell::WindowSymmetry::periodic,
                                    .nperseg = 1024,
                                    .noverlap = 512,
                                    .nfft = 1024,
                                    .detrend_mean = true};
  double best = 1e300;
  quell::Spectrum s;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    s = quell::welch(x, options);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    best = std::min(best, elapsed.count());
  }
  write_doubles(dir + "/psd.f64", s.psd.col(0));
  fmt::print("{{\"seconds\": {:.6f}, \"bins\": {}}}\n", best, s.f.size());
  return 0;
}
