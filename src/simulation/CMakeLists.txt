quell_module(simulation
  SOURCES
    lsim.cpp
    impulse.cpp
    step.cpp
    initial.cpp
    default_time_grid.cpp
    newmark.cpp
    compare_models.cpp
  DEPENDS quell::lti quell::signal)
