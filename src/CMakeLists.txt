# The modules and their layering: base -> linalg -> lti -> {analysis, simulation}; io -> lti;
# yaml -> fem -> modal -> lti; analysis -> reduction; analysis -> control; signal -> base;
# {signal, analysis, simulation} -> vibration; {simulation, control} -> hardware -> codegen.
add_library(quell_base INTERFACE)
add_library(quell::base ALIAS quell_base)
set_target_properties(quell_base PROPERTIES EXPORT_NAME base)
target_include_directories(quell_base INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(quell_base INTERFACE fmt::fmt Eigen3::Eigen)

add_subdirectory(yaml)
add_subdirectory(linalg)
add_subdirectory(lti)
add_subdirectory(analysis)
add_subdirectory(simulation)
add_subdirectory(io)
add_subdirectory(fem)
add_subdirectory(modal)
add_subdirectory(reduction)
add_subdirectory(control)
add_subdirectory(signal)
add_subdirectory(vibration)
add_subdirectory(hardware)
add_subdirectory(codegen)
add_subdirectory(study)
add_subdirectory(report)
add_subdirectory(robust)
add_subdirectory(identification)
add_subdirectory(updating)
add_subdirectory(sweep)
add_subdirectory(schedule)

# The module graph as the targets link it (scripts/check_layering.py compares it with the table of
# docs/architecture.md); the check runs with every build and as a test.
get_property(quell_module_graph GLOBAL PROPERTY QUELL_MODULE_GRAPH)
list(PREPEND quell_module_graph "base: ")
list(JOIN quell_module_graph "\n" quell_module_graph)
file(WRITE ${PROJECT_BINARY_DIR}/module_graph.txt "${quell_module_graph}\n")
add_custom_target(check_layering ALL
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
          --root ${PROJECT_SOURCE_DIR} --cmake-graph ${PROJECT_BINARY_DIR}/module_graph.txt
  COMMENT "Checking the #include lines against the module graph of docs/architecture.md"
  VERBATIM)
