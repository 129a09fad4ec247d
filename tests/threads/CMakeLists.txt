# The thread-safety stress test (docs/architecture.md, "Threads"); `make tsan` runs it under
# ThreadSanitizer.
quell_test(test_threads
  SOURCES
    test_threads.cpp
  DEPENDS quell::control quell::io quell::modal quell::signal quell::simulation quell::robust
          quell::identification quell::schedule quell::sweep quell_test_support)
target_compile_definitions(test_threads PRIVATE QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
