// libFuzzer harness: the items PATH[LOWER:UPPER] of `quell update --parameters`
// (quell::parse_parameter_bounds and the structure parameter paths of
// fem::parse_structure_parameter) on the 5-DOF arm of examples/five_dof_arm (QUELL_FUZZ_ARM).
#include "fuzz_input.hpp"
#include "quell/updating/parameter_bounds_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const quell::fem::Structure arm = quell::fem::read_structure(QUELL_FUZZ_ARM);
  return quell::fuzz::run(
      [&] { quell::parse_parameter_bounds(arm, quell::fuzz::text_of(data, size)); });
}
