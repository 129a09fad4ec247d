# The Python package `quell` (issue 17 §5): one nanobind extension, quell._quell, over the module
# libraries, plus the pure-Python layer in python/quell/. Built in the main build tree (the
# release preset; nanobind comes from the venv that scripts/python-venv.sh keeps under build/)
# or by scikit-build-core for `pip install .` (pyproject.toml; nanobind from the build env).
if(NOT SKBUILD)
  set(QUELL_PYTHON_VENV "${PROJECT_SOURCE_DIR}/build/venv" CACHE PATH
      "The virtual environment that provides nanobind, numpy and pytest")
  execute_process(COMMAND "${PROJECT_SOURCE_DIR}/scripts/python-venv.sh" "${QUELL_PYTHON_VENV}"
                  RESULT_VARIABLE venv_result)
  if(NOT venv_result EQUAL 0)
    message(FATAL_ERROR "scripts/python-venv.sh ${QUELL_PYTHON_VENV} failed (${venv_result})")
  endif()
  set(Python_EXECUTABLE "${QUELL_PYTHON_VENV}/bin/python")
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE)
find_package(nanobind CONFIG REQUIRED)

# The package as Python imports it: build/<preset>/python/quell/{__init__.py, ..., _quell.so}.
set(QUELL_PYTHON_DIR "${CMAKE_CURRENT_BINARY_DIR}")
set(quell_python_sources
  __init__.py
  _interop.py
  fem.py
  modal.py
  study.py
  hardware.py
  codegen.py
  schedule.py
  py.typed)

nanobind_add_module(_quell NB_STATIC
  src/module.cpp
  src/errors.cpp
  src/lti.cpp
  src/io.cpp
  src/analysis.cpp
  src/simulation.cpp
  src/reduction.cpp
  src/control.cpp
  src/signal.cpp
  src/structures.cpp
  src/study.cpp
  src/toolbox_analysis.cpp
  src/toolbox_lti.cpp
  src/toolbox_control.cpp
  src/hardware.cpp
  src/codegen.cpp
  src/robust.cpp
  src/identification.cpp
  src/sweep.cpp
  src/updating.cpp
  src/schedule.cpp)
# nanobind's and Python's headers are not written for quell's warning flags.
set_property(TARGET nanobind-static PROPERTY SYSTEM ON)
target_link_libraries(_quell PRIVATE quell::analysis quell::simulation quell::io quell::modal
                      quell::reduction quell::control quell::signal quell::fem quell::study
                      quell::report quell::hardware quell::codegen quell::robust
                      quell::identification quell::sweep quell::updating quell::schedule
                      quell_warnings)
set_target_properties(_quell PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${QUELL_PYTHON_DIR}/quell")
# The module's own references bind inside it (no interposition by other extensions' symbols).
target_link_options(_quell PRIVATE -Wl,-Bsymbolic)
foreach(file IN LISTS quell_python_sources)
  configure_file(quell/${file} "${QUELL_PYTHON_DIR}/quell/${file}" COPYONLY)
endforeach()
# The type stubs of the extension, from nanobind's stubgen on the built module.
nanobind_add_stub(_quell_stub
  MODULE quell._quell
  OUTPUT "${QUELL_PYTHON_DIR}/quell/_quell.pyi"
  PYTHON_PATH "${QUELL_PYTHON_DIR}"
  DEPENDS _quell)

install(TARGETS _quell LIBRARY DESTINATION quell COMPONENT python)
list(TRANSFORM quell_python_sources PREPEND "${QUELL_PYTHON_DIR}/quell/")
install(FILES ${quell_python_sources} "${QUELL_PYTHON_DIR}/quell/_quell.pyi"
        DESTINATION quell COMPONENT python)

if(QUELL_BUILD_TESTS AND NOT SKBUILD)
  # pytest against the package of this build tree; the CLI results it compares with come from
  # the quell binary of the same tree.
  add_test(NAME python.venv
           COMMAND "${PROJECT_SOURCE_DIR}/scripts/python-venv.sh" "${QUELL_PYTHON_VENV}")
  set_tests_properties(python.venv PROPERTIES FIXTURES_SETUP python_venv)
  add_test(NAME python.pytest
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                   "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python.pytest PROPERTIES FIXTURES_REQUIRED python_venv
    ENVIRONMENT "PYTHONPATH=${QUELL_PYTHON_DIR};QUELL_CLI=$<TARGET_FILE:quell>;QUELL_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endif()
