// libFuzzer harness: the pole list of `quell place --poles` (quell::parse_pole_list). The parsed
// poles, printed with 17 significant digits as a+bi, must parse back to the same numbers.
#include <fmt/format.h>

#include <string>

#include "fuzz_input.hpp"
#include "quell/control/pole_list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quell::fuzz::run([&] {
    const quell::ComplexVector poles = quell::parse_pole_list(quell::fuzz::text_of(data, size));
    std::string text;
    for (const quell::Complex& p : poles)
      text += fmt::format("{}{:.17g}{:+.17g}i", text.empty() ? "" : ",", p.real(), p.imag());
    if (quell::parse_pole_list(text) != poles) {
      std::fprintf(stderr, "quell fuzz: '%s' does not parse back to its poles\n", text.c_str());
      std::abort();
    }
  });
}
