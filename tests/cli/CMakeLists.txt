quell_test(test_cli SOURCES cli_test.cpp test_cli_ss.cpp test_cli_reduce.cpp test_cli_transient.cpp test_cli_lqr.cpp
           test_cli_hinf.cpp test_cli_signal.cpp test_cli_vibration.cpp
           test_cli_loop.cpp test_cli_hardware.cpp test_cli_run.cpp
           test_cli_codegen.cpp test_cli_report_render.cpp test_cli_demo.cpp
           test_cli_time_series_files.cpp test_cli_norm.cpp test_cli_toolbox.cpp test_cli_toolbox2.cpp test_cli_identification.cpp test_cli_ident.cpp
           test_cli_run_joint_angles.cpp
           test_cli_pose.cpp
           test_cli_run_identify.cpp
           DEPENDS quell::io quell_test_support)
target_compile_definitions(test_cli PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                           QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli quell)

quell_test(test_cli_robust SOURCES test_cli_mussv.cpp test_cli_wcgain.cpp test_cli_musyn.cpp test_cli_run_robust.cpp test_cli_robust_delay.cpp test_cli_robust_array.cpp DEPENDS quell::io quell::robust quell_test_support)
target_compile_definitions(test_cli_robust PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                                  QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_robust quell)

# Hostile input and faults (NaN/Inf in files; allocation failure, a full disk, SIGINT/SIGKILL):
# its own executable, since its tests spawn and signal processes and mount a namespace.
quell_test(test_cli_faults SOURCES test_cli_faults.cpp test_cli_nonfinite.cpp DEPENDS quell::io)
target_compile_definitions(test_cli_faults PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                                  QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_faults quell)

# quell update (model updating): its own executable, linking the modal module for its oracles.
quell_test(test_cli_update SOURCES test_cli_update.cpp DEPENDS quell::modal quell_test_support)
target_compile_definitions(test_cli_update PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                                  QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_update quell)
# quell sweep (issue 21): its own executable, since its tests spawn, signal and (with MPI) run
# processes under mpirun.
quell_test(test_cli_sweep SOURCES test_cli_sweep.cpp DEPENDS quell::io quell_test_support)
target_compile_definitions(test_cli_sweep PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                                 QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_sweep quell)

# quell sweep under mpirun (issue 21): when CMake found MPI and its launcher.
if(TARGET MPI::MPI_CXX AND MPIEXEC_EXECUTABLE)
  quell_test(test_cli_sweep_mpi SOURCES test_cli_sweep_mpi.cpp DEPENDS quell::io quell_test_support)
  target_compile_definitions(test_cli_sweep_mpi PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                                       QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_cli_sweep_mpi quell quell-mpi)
endif()

# quell pil (issue 23): runs avr-gcc/simavr and arm-none-eabi-gcc/qemu-system-arm when installed.
quell_test(test_cli_pil SOURCES test_cli_pil.cpp DEPENDS quell::io)
target_compile_definitions(test_cli_pil PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                               QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_pil quell)
# quell's own 5-DOF arm (issue 20): Table 2.2 through `quell modal`.
quell_test(test_cli_five_dof_arm SOURCES test_cli_five_dof_arm.cpp DEPENDS quell::io)
target_compile_definitions(test_cli_five_dof_arm PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                                        QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_five_dof_arm quell)
# quell schedule (issue 21): gain scheduling over poses, its exit codes and its several variables.
quell_test(test_cli_schedule SOURCES test_cli_schedule.cpp DEPENDS quell::io)
target_compile_definitions(test_cli_schedule PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                                    QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_schedule quell)
# quell schedule -o and quell codegen --schedule (issue 21): the schedule file and its generated C.
quell_test(test_cli_schedule_codegen SOURCES test_cli_schedule_codegen.cpp
           DEPENDS quell::schedule quell::codegen)
target_compile_definitions(test_cli_schedule_codegen PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                                             QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_schedule_codegen quell)

# quell ucover (issue 19): the cover of a set of plants.
quell_test(test_cli_ucover SOURCES test_cli_ucover.cpp DEPENDS quell::io quell::analysis)
target_compile_definitions(test_cli_ucover PRIVATE QUELL_EXE="$<TARGET_FILE:quell>"
                                                  QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_ucover quell)
