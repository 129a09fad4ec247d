# The command line's objects, compiled once for the two executables below.
add_library(quell_cli OBJECT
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
  cmd_musyn.cpp

  interrupt_cleanup.cpp
  cmd_schedule.cpp
  cmd_pil.cpp
  work_directory.cpp
  cmd_ucover.cpp)
set(quell_cli_libraries quell::analysis quell::simulation quell::io quell::modal quell::reduction
    quell::control quell::vibration quell::hardware quell::codegen quell::yaml quell::signal
    quell::study quell::report quell::identification quell::robust quell::sweep quell::updating
    quell::schedule CLI11::CLI11)
target_link_libraries(quell_cli PRIVATE ${quell_cli_libraries} quell_warnings)
# A position-dependent executable, though the libraries are PIC for the Python extension: a PIE
# start spends ~6 ms more in relocations (15 against 9 ms for `quell --version`). Its third-party
# libraries come from their static archives (cmake/quellDependencies.cmake).
set_target_properties(quell_cli PROPERTIES POSITION_INDEPENDENT_CODE OFF)
# `quell` has no MPI in its process; under an MPI launcher `quell sweep` replaces itself with
# `quell-mpi` beside it, the same objects on OpenMPI (src/sweep/CMakeLists.txt says why).
add_executable(quell $<TARGET_OBJECTS:quell_cli>)
target_link_libraries(quell PRIVATE ${quell_cli_libraries} quell_sweep_without_mpi)
set(quell_executables quell)
if(TARGET quell_sweep_mpi)
  add_executable(quell-mpi $<TARGET_OBJECTS:quell_cli>)
  target_link_libraries(quell-mpi PRIVATE ${quell_cli_libraries} quell_sweep_mpi)
  add_dependencies(quell quell-mpi)
  list(APPEND quell_executables quell-mpi)
endif()
# SLICOT and then LAPACK last: with the MPI archives after the modules, CMake's order of the static
# archives put OpenBLAS before SLICOT, whose LAPACK calls were then unresolved.
foreach(executable IN LISTS quell_executables)
  target_link_libraries(${executable} PRIVATE slicot::slicot quell_lapack)
endforeach()
# In a shared build (the sanitizer preset) the modules link the shared dependencies; the
# executable takes them too, never a second, static copy in the same process.
if(NOT BUILD_SHARED_LIBS)
  set_target_properties(${quell_executables} PROPERTIES QUELL_STATIC_DEPENDENCIES ON)
endif()
set_target_properties(${quell_executables} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
foreach(executable IN LISTS quell_executables)
  target_link_options(${executable} PRIVATE -no-pie)
endforeach()
