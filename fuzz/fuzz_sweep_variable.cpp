// libFuzzer harness: the `--over PATH=LIST` grammar of quell sweep
// (quell::sweep::parse_sweep_variable), the swept field's first value written into the case of
// examples/five_dof (override_fields, QUELL_FUZZ_CASE_DIR), and `--shard i/N` (parse_shard).
#include "fuzz_input.hpp"
#include "quell/base/text.hpp"
#include "quell/sweep/case_override.hpp"
#include "quell/sweep/shard.hpp"
#include "quell/sweep/sweep_variable.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string case_text = quell::read_text_file(QUELL_FUZZ_CASE_DIR "/case.yaml");
  const std::string_view text = quell::fuzz::text_of(data, size);
  quell::fuzz::run([&] {
    const quell::sweep::SweepVariable v = quell::sweep::parse_sweep_variable(text);
    quell::sweep::override_fields(case_text, "case.yaml", {v.path}, {v.values.front()});
  });
  return quell::fuzz::run([&] { quell::sweep::parse_shard(text); });
}
