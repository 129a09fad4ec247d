# The vibration module (issue 6): excitation generators (white, uniform, sines, ISO 8608 terrain)
# and transmissibility (SDOF closed form, harmonic from a model, random from time series).
quell_module(vibration
  SOURCES
    sample_grid.cpp
    white_noise.cpp
    sine_excitation.cpp
    iso8608.cpp
    sdof_transmissibility.cpp
    base_displacement_model.cpp
    harmonic_transmissibility.cpp
    base_motion_simulation.cpp
    random_transmissibility.cpp
    transmissibility_peaks.cpp
  DEPENDS quell::signal quell::analysis quell::simulation)
