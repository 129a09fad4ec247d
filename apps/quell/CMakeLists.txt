add_executable(quell
  main.cpp
  cmd_info.cpp
  cmd_poles.cpp
  cmd_norm.cpp
  cmd_bode.cpp
  cmd_c2d.cpp
  cmd_sim.cpp
  cmd_gram.cpp
  cmd_riccati.cpp
  cmd_modal.cpp
  cmd_ss.cpp
  cmd_reduce.cpp
  cmd_transient.cpp
  plant_source.cpp
  cmd_lqr.cpp
  cmd_hinf.cpp
  cmd_signal.cpp
  cmd_vibration.cpp
  cmd_loop.cpp
  cmd_hardware.cpp
  cmd_run.cpp
  cmd_codegen.cpp
  cmd_margin.cpp
  cmd_zero.cpp
  cmd_place.cpp
  cmd_minreal.cpp
  cmd_d2c.cpp
  cmd_dss.cpp
  cmd_identify.cpp
  cmd_robust.cpp
  cmd_update.cpp
  cmd_sweep.cpp
  uncertain_plant_input.cpp

  interrupt_cleanup.cpp)
target_link_libraries(quell PRIVATE quell::analysis quell::simulation quell::io quell::modal quell::reduction quell::control quell::vibration quell::hardware quell::codegen quell::yaml
                                    quell::signal quell::study quell::report quell::identification quell::robust quell::sweep CLI11::CLI11
                                    quell_warnings)
# A position-dependent executable, though the libraries are PIC for the Python extension: a PIE
# start spends ~6 ms more in relocations (15 against 9 ms for `quell --version`). Its third-party
# libraries come from their static archives (cmake/quellDependencies.cmake).
set_target_properties(quell PROPERTIES POSITION_INDEPENDENT_CODE OFF QUELL_STATIC_DEPENDENCIES ON)
target_link_options(quell PRIVATE -no-pie)
target_link_libraries(quell PRIVATE quell::updating)
