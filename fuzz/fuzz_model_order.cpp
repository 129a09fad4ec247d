// libFuzzer harness: `quell ident --order` (quell::parse_model_order) and `quell modes --orders`
// (parse_model_order_range). A parsed order or range, printed, must parse back to itself.
#include <string>

#include "fuzz_input.hpp"
#include "quell/identification/model_order_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = quell::fuzz::text_of(data, size);
  quell::fuzz::run([&] {
    const Eigen::Index order = quell::parse_model_order(text);
    if (quell::parse_model_order(order == 0 ? "auto" : std::to_string(order)) != order) {
      std::fprintf(stderr, "quell fuzz: order %ld does not parse back\n", long(order));
      std::abort();
    }
  });
  return quell::fuzz::run([&] {
    const quell::ModelOrderRange r = quell::parse_model_order_range(text);
    const quell::ModelOrderRange again =
        quell::parse_model_order_range(std::to_string(r.min) + ":" + std::to_string(r.max));
    if (again.min != r.min || again.max != r.max) {
      std::fprintf(stderr, "quell fuzz: orders %ld:%ld do not parse back\n", long(r.min),
                   long(r.max));
      std::abort();
    }
  });
}
