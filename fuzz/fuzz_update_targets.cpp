// libFuzzer harness: the target file of `quell update --targets` (YAML,
// quell::parse_update_targets; docs/update-targets.md).
#include "fuzz_input.hpp"
#include "quell/updating/update_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quell::fuzz::run(
      [&] { quell::parse_update_targets(quell::fuzz::text_of(data, size), "targets.yaml"); });
}
