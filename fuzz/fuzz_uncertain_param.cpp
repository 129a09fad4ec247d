// libFuzzer harness: the uncertain parameters of `--param` (robstab, wcgain;
// quell::parse_affine_parameter) on a model of 4 DOFs: the lumped mass or spring pattern and
// its range.
#include "fuzz_input.hpp"
#include "quell/robust/affine_parameter_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quell::fuzz::run(
      [&] { quell::parse_affine_parameter(quell::fuzz::text_of(data, size), 4); });
}
