# The control module (issue 5): LQR, Kalman filter / LQE, LQG; H-infinity synthesis later.
quell_module(control
  SOURCES
    quadratic_checks.cpp
    lqr.cpp
    lqe.cpp
    lqg.cpp
  DEPENDS quell::analysis)
