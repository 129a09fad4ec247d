// The quell side of bench/compare_octave_reduction.sh: times the controllability Gramian, hsvd (all
// values, and the 10 leading ones) and the reduction to 10 states
// (matched DC and balanced truncation, without the H∞ error) on the model files the script wrote
// with Octave, and prints the seconds as one JSON object per model.
// Usage: compare_octave_reduction MODEL.mat...
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

#include "median_time.hpp"
#include "quell/analysis/gram.hpp"
#include "quell/base/heap.hpp"
#include "quell/io/model_file.hpp"
#include "quell/reduction/balreal.hpp"
#include "quell/reduction/reduce.hpp"

int main(int argc, char** argv) {
  quell::keep_freed_memory();
  if (argc < 2) {
    fmt::print(stderr, "usage: compare_octave_reduction MODEL.mat...\n");
    return 2;
  }
  for (int k = 1; k < argc; ++k) {
    const quell::StateSpace sys = quell::read_model(argv[k]);
    double checksum = 0.0;  // keeps the work observable
    const auto reduce_with = [&](quell::ReductionMethod method) {
      return quell::bench::median_seconds(3, [&] {
        checksum += quell::reduce(sys, {.method = method, .order = 10, .compute_hinf_error = false})
                        .sys.A()
                        .sum();
      });
    };
    const double gram_s = quell::bench::median_seconds(
        3, [&] { checksum += quell::gram(sys, quell::GramianType::controllability).trace(); });
    const double hsvd_s =
        quell::bench::median_seconds(3, [&] { checksum += quell::hsvd(sys).sum(); });
    const double hsv10_s =
        quell::bench::median_seconds(3, [&] { checksum += quell::hsvd(sys, 10).sum(); });
    const double spa_s = reduce_with(quell::ReductionMethod::match_dc);
    const double bta_s = reduce_with(quell::ReductionMethod::truncate);
    fmt::print(
        "{{\"states\": {}, \"gram\": {:.6g}, \"hsvd\": {:.6g}, \"hsv10\": {:.6g}, "
        "\"spa\": {:.6g}, \"bta\": {:.6g}, \"checksum\": {:.3g}}}\n",
        sys.nx(), gram_s, hsvd_s, hsv10_s, spa_s, bta_s, checksum);
  }
  return 0;
}
