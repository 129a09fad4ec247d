# The codegen module (issue 8): a controller as portable C99 and a Teensy 4.1 sketch, with the
# host-in-the-loop check of the generated code; processor-in-the-loop on emulated boards (issue 23).
quell_module(codegen
  SOURCES
    controller_realization.cpp
    float32_error_bound.cpp
    impulse_sums.cpp
    fixed_point_scaling.cpp
    c_text.cpp
    c99_emitter.cpp
    fixed_point_emitter.cpp
    teensy_sketch.cpp
    shell_command.cpp
    c_compiler.cpp
    compiled_controller.cpp
    host_in_the_loop.cpp
    pil_target.cpp
    pil_harness.cpp
    processor_in_the_loop.cpp
    scheduled_c99_emitter.cpp
    scheduled_float32_bound.cpp
  DEPENDS quell::hardware quell::control quell::schedule)
target_link_libraries(quell_codegen PRIVATE ${CMAKE_DL_LIBS})
