# The control module (issue 5): LQR, Kalman filter / LQE, LQG, mixed-sensitivity weights and
# generalized plants, H-infinity synthesis, controller reduction and discretization.
quell_module(control
  SOURCES
    quadratic_checks.cpp
    lqr.cpp
    lqe.cpp
    lqg.cpp
    makeweight.cpp
    augw.cpp
    noisy_plant.cpp
    hinf_assumptions.cpp
    hinfsyn.cpp
    h2syn.cpp
    controller_reduction.cpp
    loop_analysis.cpp
    place.cpp
    pole_list.cpp
    weight_text.cpp
  DEPENDS quell::analysis quell::reduction quell::simulation)
