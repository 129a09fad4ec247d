// libFuzzer harness: the frequency response table of `quell fitfrf` (read_csv with the first
// column f, quell::frequency_response_table), and vector fitting (Gustavsen & Semlyen 1999) of
// the samples it gives, with few poles and relocations so that an input stays fast.
#include "fuzz_input.hpp"
#include "quell/identification/frequency_response_table.hpp"
#include "quell/identification/vector_fitting.hpp"
#include "quell/io/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quell::fuzz::run([&] {
    const quell::MeasuredFrequencyResponse frf = quell::frequency_response_table(
        quell::read_csv(quell::fuzz::input_file(data, size, ".csv"), "f"), {}, 0.0, 1e6, "outputs",
        "frf.csv");
    constexpr std::size_t kMostFrequencies = 256;  // vector fitting is O(K N²) per relocation
    if (frf.response.size() > kMostFrequencies) return;
    quell::vector_fitting(frf.w, frf.response, {.order = 2, .max_iterations = 3});
  });
}
