cmake_minimum_required(VERSION 3.25)
project(quell VERSION 0.1.0 LANGUAGES C CXX Fortran
        DESCRIPTION "Active vibration control of flexible structures and manipulators")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(QUELL_WERROR "Treat compiler warnings as errors" OFF)
option(QUELL_BUILD_TESTS "Build the tests" ON)
option(QUELL_BUILD_BENCH "Build the Google Benchmarks" ON)
option(QUELL_BUILD_PYTHON "Build the Python extension (nanobind, from a venv under build/)" OFF)
if(QUELL_BUILD_PYTHON AND NOT DEFINED CMAKE_POSITION_INDEPENDENT_CODE)
  # The extension module links the static module libraries: they must be position independent.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# A shared build (BUILD_SHARED_LIBS, the sanitizer preset: CMakePresets.json): the installed modules
# find each other beside themselves.
if(BUILD_SHARED_LIBS)
  set(CMAKE_INSTALL_RPATH "$ORIGIN")
endif()

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

add_subdirectory(src)
add_subdirectory(apps/quell)
include(cmake/Install.cmake)

# The fixtures the tests and the benchmarks share (tests/support), built when one of them needs it.
if(QUELL_BUILD_TESTS OR QUELL_BUILD_BENCH)
  add_subdirectory(tests/support EXCLUDE_FROM_ALL)
endif()
if(QUELL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After enable_testing(): the package's pytest suite is a ctest of this tree.
if(QUELL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(QUELL_BUILD_BENCH)
  # Built by `make bench` (target `benchmarks`), not by the default build that `make test` runs.
  add_subdirectory(bench EXCLUDE_FROM_ALL)
  get_property(quell_bench_targets DIRECTORY bench PROPERTY BUILDSYSTEM_TARGETS)
  add_custom_target(benchmarks DEPENDS ${quell_bench_targets})
endif()
# The readers' libFuzzer harnesses and their regression replays (fuzz/README.md).
add_subdirectory(fuzz)
