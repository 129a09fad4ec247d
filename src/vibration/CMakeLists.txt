# The vibration module (issue 6): excitation generators (white, uniform, sines, ISO 8608 terrain)
# and transmissibility (SDOF closed form, harmonic from a model, random from time series).
quell_module(vibration
  SOURCES
    placeholder.cpp
  DEPENDS quell::signal quell::analysis quell::simulation)
