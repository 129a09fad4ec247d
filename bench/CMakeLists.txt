# Google Benchmarks, one file per module; never run by `make test`. Their main() is
# benchmark_main.cpp (quell's process settings, then Google Benchmark's).
function(quell_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} benchmark_main.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} quell_warnings benchmark::benchmark)
endfunction()

quell_bench(bench_linalg SOURCES bench_linalg.cpp DEPENDS quell::linalg)
quell_bench(bench_analysis SOURCES bench_analysis.cpp DEPENDS quell::analysis quell_test_support)
quell_bench(bench_simulation SOURCES bench_simulation.cpp DEPENDS quell::simulation)
quell_bench(bench_io SOURCES bench_io.cpp DEPENDS quell::io quell_test_support)  # TempDir
quell_bench(bench_fem SOURCES bench_fem.cpp DEPENDS quell::modal quell_test_support)
quell_bench(bench_reduction SOURCES bench_reduction.cpp DEPENDS quell::reduction quell_test_support)
quell_bench(bench_control SOURCES bench_control.cpp DEPENDS quell::control quell_test_support)
quell_bench(bench_newmark SOURCES bench_newmark.cpp DEPENDS quell::simulation)
quell_bench(bench_signal SOURCES bench_signal.cpp DEPENDS quell::signal)
quell_bench(bench_vibration SOURCES bench_vibration.cpp DEPENDS quell::vibration)
quell_bench(bench_hardware SOURCES bench_hardware.cpp DEPENDS quell::hardware)
quell_bench(bench_codegen SOURCES bench_codegen.cpp DEPENDS quell::codegen)
quell_bench(bench_toolbox SOURCES bench_toolbox.cpp DEPENDS quell::control)
quell_bench(bench_robust SOURCES bench_robust.cpp DEPENDS quell::robust quell_test_support)
quell_bench(bench_study SOURCES bench_study.cpp DEPENDS quell::study quell_test_support)
quell_bench(bench_robust_five_dof SOURCES bench_robust_five_dof.cpp DEPENDS quell::robust quell_test_support)

# The quell side of bench/compare_octave.sh.
add_executable(compare_octave compare_octave.cpp)
target_link_libraries(compare_octave PRIVATE quell::analysis quell::simulation quell::io
                                             quell_warnings)

# The quell side of bench/compare_octave_reduction.sh.
add_executable(compare_octave_reduction compare_octave_reduction.cpp)
target_link_libraries(compare_octave_reduction PRIVATE quell::reduction quell::io quell_warnings)

# The quell side of bench/compare_scipy.sh.
add_executable(compare_scipy compare_scipy.cpp)
target_link_libraries(compare_scipy PRIVATE quell::modal quell_warnings)

# The quell side of bench/compare_octave_lqr.sh.
add_executable(compare_octave_lqr compare_octave_lqr.cpp)
target_link_libraries(compare_octave_lqr PRIVATE quell::control quell::io quell_warnings)

# The quell side of bench/compare_octave_hinfsyn.sh.
add_executable(compare_octave_hinfsyn compare_octave_hinfsyn.cpp)
target_link_libraries(compare_octave_hinfsyn PRIVATE quell::control quell::io quell_warnings)

# The quell side of bench/compare_scipy_welch.sh.
add_executable(compare_scipy_welch compare_scipy_welch.cpp)
target_link_libraries(compare_scipy_welch PRIVATE quell::signal quell::io quell_warnings)
quell_bench(bench_identification SOURCES bench_identification.cpp DEPENDS quell::identification quell::simulation quell::signal)
quell_bench(bench_updating SOURCES bench_updating.cpp DEPENDS quell::updating)
quell_bench(bench_sweep SOURCES bench_sweep.cpp DEPENDS quell::sweep quell::schedule quell_test_support
            quell::report)
quell_bench(bench_schedule SOURCES bench_schedule.cpp DEPENDS quell::schedule quell::codegen quell_test_support)
