# The codegen tests compile generated C with the system compiler (gcc) and, when installed,
# arm-none-eabi-gcc; tests/codegen/data/sketch_harness.cpp is built at run time, not here.
quell_test(test_codegen
  SOURCES
    test_c99_emitter.cpp
    test_thesis_designs.cpp
    test_teensy_sketch.cpp
    test_processor_in_the_loop.cpp
    test_fixed_point.cpp
    test_fixed_point_closed_loop.cpp
  DEPENDS quell::codegen quell::modal quell::reduction quell_test_support)
target_compile_definitions(test_codegen PRIVATE QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
