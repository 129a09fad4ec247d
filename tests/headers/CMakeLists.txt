# Every public header compiles on its own (it includes what it uses): one generated translation
# unit per header, never merged by the unity build, built by the test (ccache makes a rerun cheap).
file(GLOB_RECURSE quell_public_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/quell/*.hpp)
set(quell_header_sources "")
foreach(header IN LISTS quell_public_headers)
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/alone/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
  list(APPEND quell_header_sources ${source})
endforeach()
add_library(quell_headers_alone OBJECT EXCLUDE_FROM_ALL ${quell_header_sources})
set_target_properties(quell_headers_alone PROPERTIES UNITY_BUILD OFF)
target_include_directories(quell_headers_alone PRIVATE ${PROJECT_SOURCE_DIR}/include)
# Only the outside libraries the public headers may use (those quellConfig.cmake provides).
target_link_libraries(quell_headers_alone PRIVATE quell_warnings Eigen3::Eigen fmt::fmt
                      nlohmann_json::nlohmann_json yaml-cpp)
# The longest test of the suite (~2 CPU-s per header, nearly all of it parsing Eigen; compiling
# without code generation saves nothing measurable): its translation units build in parallel, and
# a high COST starts it first so that the other tests fill the cores beside it. Label `static`: it
# runs no code, so the sanitizer suite (`make sanitize`) leaves it to `make test`.
cmake_host_system_information(RESULT quell_host_cores QUERY NUMBER_OF_LOGICAL_CORES)
add_test(NAME headers.compile_alone
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target quell_headers_alone
                 --parallel ${quell_host_cores})
set_tests_properties(headers.compile_alone PROPERTIES TIMEOUT 900 COST 10000 LABELS static)
