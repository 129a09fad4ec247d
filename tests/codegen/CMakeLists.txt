quell_test(test_codegen SOURCES test_c99_emitter.cpp DEPENDS quell::codegen)
target_compile_definitions(test_codegen PRIVATE QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
