// libFuzzer harness: the result store of quell sweep as --resume, export and merge open it (an
// SQLite file, quell::sweep::ResultStore::open; docs/sweep-store.md), with every point read
// back. A corrupted or foreign file must be a FileError, never a crash.
#include "fuzz_input.hpp"
#include "quell/sweep/result_store.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path store = quell::fuzz::input_file(data, size, ".db");
  for (const char* log : {"-wal", "-shm", "-journal"}) {  // none left by the previous input
    std::error_code ignored;
    std::filesystem::remove(store.string() + log, ignored);
  }
  return quell::fuzz::run([&] {
    const quell::sweep::ResultStore opened = quell::sweep::ResultStore::open(store);
    opened.completed();
    opened.records();
  });
}
