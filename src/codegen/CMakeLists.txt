# The codegen module (issue 8): a controller as portable C99 and a Teensy 4.1 sketch, with the
# host-in-the-loop check of the generated code.
quell_module(codegen
  SOURCES
    c99_emitter.cpp
  DEPENDS quell::hardware quell::control)
