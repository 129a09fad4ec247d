quell_module(simulation
  SOURCES
    lsim.cpp
    impulse.cpp
    step.cpp
    initial.cpp
    default_time_grid.cpp
    newmark.cpp
    compare_models.cpp
    sampled_controller.cpp
  DEPENDS quell::lti quell::signal)
