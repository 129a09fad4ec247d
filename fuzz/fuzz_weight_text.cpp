// libFuzzer harness: the weights of `quell augw`/`mixsyn` `--ws`, `--wu`, `--wt` as text
// (quell::parse_weight): a gain, or dc,wc,hf made into a weight by makeweight.
#include "fuzz_input.hpp"
#include "quell/control/weight_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quell::fuzz::run([&] { quell::parse_weight("--ws", quell::fuzz::text_of(data, size)); });
}
