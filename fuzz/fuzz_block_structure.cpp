// libFuzzer harness: the block structures of `--blocks` (mussv, robstab, musyn) in MATLAB's
// mussv notation (quell::parse_block_structure). A parsed structure must print (to_string) as
// text that parses back to the same blocks.
#include <algorithm>

#include "fuzz_input.hpp"
#include "quell/robust/block_structure.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quell::fuzz::run([&] {
    const quell::BlockStructure blocks =
        quell::parse_block_structure(quell::fuzz::text_of(data, size));
    const quell::BlockStructure again = quell::parse_block_structure(quell::to_string(blocks));
    const auto same = [](const quell::UncertaintyBlock& a, const quell::UncertaintyBlock& b) {
      return a.kind == b.kind && a.rows == b.rows && a.cols == b.cols;
    };
    if (!std::equal(blocks.begin(), blocks.end(), again.begin(), again.end(), same)) {
      std::fprintf(stderr, "quell fuzz: '%s' does not parse back to its blocks\n",
                   quell::to_string(blocks).c_str());
      std::abort();
    }
    quell::perturbation_rows(blocks);
    quell::perturbation_cols(blocks);
  });
}
