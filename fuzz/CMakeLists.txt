# libFuzzer harnesses of quell's readers (fuzz/README.md). Each harness is built twice:
# - replay_NAME (with the tests): the harness with fuzz/replay_main.cpp instead of libFuzzer;
#   the ctest fuzz_replay.NAME feeds it every file of fuzz/regressions/NAME and the seeds;
# - fuzz_NAME (QUELL_FUZZ=ON, the `fuzz` preset: clang, -fsanitize=fuzzer,address,undefined):
#   the fuzzer that `make fuzz` runs.
option(QUELL_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)

set(quell_examples ${PROJECT_SOURCE_DIR}/examples)

# quell_fuzz_harness(NAME DEPENDS targets... SEEDS files-or-directories... [DEFINES NAME=VALUE...])
function(quell_fuzz_harness name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;SEEDS;DEFINES" ${ARGN})
  set(seeds ${ARG_SEEDS})
  foreach(dir regressions seeds)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${name})
      list(APPEND seeds ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${name})
    endif()
  endforeach()
  if(QUELL_BUILD_TESTS)
    add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
    target_link_libraries(replay_${name} PRIVATE ${ARG_DEPENDS} quell_warnings)
    target_compile_definitions(replay_${name} PRIVATE ${ARG_DEFINES})
    add_test(NAME fuzz_replay.${name} COMMAND replay_${name} ${seeds})
  endif()
  if(QUELL_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPENDS} quell_warnings)
    target_compile_definitions(fuzz_${name} PRIVATE ${ARG_DEFINES})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_property(GLOBAL APPEND PROPERTY quell_fuzzers fuzz_${name})
  endif()
  # The seed list for fuzz/run.sh (one line per path), next to the fuzzer.
  list(JOIN seeds "\n" seed_lines)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds_${name}.txt "${seed_lines}\n")
endfunction()

quell_fuzz_harness(structure DEPENDS quell::fem
  SEEDS ${quell_examples}/cantilever/structure.yaml ${quell_examples}/chapter2/two_link_locked.yaml
  ${quell_examples}/five_dof_arm/arm.yaml ${quell_examples}/two_link/structure.yaml
  ${quell_examples}/two_link/structure_update_timoshenko.yaml)
quell_fuzz_harness(matrix_market DEPENDS quell::fem)
quell_fuzz_harness(model_json DEPENDS quell::io
  SEEDS ${quell_examples}/codegen/five_dof/plant.json ${quell_examples}/codegen/five_dof/K.json)
quell_fuzz_harness(mat DEPENDS quell::io quell_matio SEEDS ${PROJECT_SOURCE_DIR}/tests/io/data/octave_sys_v6.mat
  ${PROJECT_SOURCE_DIR}/tests/io/data/octave_sys_v7.mat)
quell_fuzz_harness(npy DEPENDS quell::io)
quell_fuzz_harness(csv DEPENDS quell::io)
quell_fuzz_harness(modal_table DEPENDS quell::modal
  SEEDS ${quell_examples}/cantilever/cantilever_modes.csv ${quell_examples}/five_dof/fivedof_modes.csv)
quell_fuzz_harness(calculix DEPENDS quell::modal SEEDS ${PROJECT_SOURCE_DIR}/tests/modal/data)
quell_fuzz_harness(motor DEPENDS quell::hardware SEEDS ${quell_examples}/motors/mst342c02.yaml)
quell_fuzz_harness(sensor DEPENDS quell::hardware SEEDS ${quell_examples}/sensors/bk4370_arduino.yaml)
quell_fuzz_harness(actuators DEPENDS quell::hardware SEEDS ${quell_examples}/five_dof/actuators.yaml)
# The case file's paths resolve against examples/five_dof (fuzz_case.cpp); seeds/case holds the
# other examples' cases with their paths rewritten relative to that directory.
file(GLOB quell_example_cases ${quell_examples}/*/case*.yaml)
quell_fuzz_harness(case DEPENDS quell::study SEEDS ${quell_example_cases}
  DEFINES QUELL_FUZZ_CASE_DIR="${quell_examples}/five_dof")

# The readers added since (issue 24's second round): the FRF table of fitfrf, the pose strings,
# the sweep's --over and --shard, --blocks, --param, update targets and --parameters, the
# identification records, the sweep store.
set(quell_arm ${quell_examples}/five_dof_arm/arm.yaml)
quell_fuzz_harness(frf_table DEPENDS quell::identification quell::io)
quell_fuzz_harness(pose DEPENDS quell::fem DEFINES QUELL_FUZZ_ARM="${quell_arm}")
quell_fuzz_harness(sweep_variable DEPENDS quell::sweep
  DEFINES QUELL_FUZZ_CASE_DIR="${quell_examples}/five_dof")
quell_fuzz_harness(block_structure DEPENDS quell::robust)
quell_fuzz_harness(uncertain_param DEPENDS quell::robust)
quell_fuzz_harness(update_targets DEPENDS quell::updating
  SEEDS ${quell_examples}/five_dof_arm/table_2_2_targets.yaml
  ${quell_examples}/two_link/update_targets.yaml)
quell_fuzz_harness(parameter_bounds DEPENDS quell::updating DEFINES QUELL_FUZZ_ARM="${quell_arm}")
quell_fuzz_harness(ident_records DEPENDS quell::identification quell::io quell::signal)
quell_fuzz_harness(sweep_store DEPENDS quell::sweep)
# The option texts moved from the CLI into the library (issue 24's third round): --poles of place,
# --ws/--wu/--wt of augw and mixsyn, --order of ident and --orders of modes.
quell_fuzz_harness(pole_list DEPENDS quell::control)
quell_fuzz_harness(weight_text DEPENDS quell::control)
quell_fuzz_harness(model_order DEPENDS quell::identification)

if(QUELL_FUZZ)
  get_property(fuzzers GLOBAL PROPERTY quell_fuzzers)
  add_custom_target(fuzzers DEPENDS ${fuzzers})
endif()
