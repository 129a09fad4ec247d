// libFuzzer harness: the case file reader of `quell run` (YAML, quell::study::parse_case;
// docs/case-file.md). The case resolves its relative paths against examples/five_dof
// (QUELL_FUZZ_CASE_DIR), whose files exist, so that inputs get past model.source and the
// hardware and disturbance files to the fields behind them; the reader only checks that they
// exist, it does not open them.
#include "fuzz_input.hpp"
#include "quell/study/case_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quell::fuzz::run([&] {
    quell::study::parse_case(quell::fuzz::text_of(data, size), QUELL_FUZZ_CASE_DIR "/case.yaml");
  });
}
