# quell_test_support (issue 17 §2): the fixtures the tests and the benchmarks share, one library —
# the thesis models and designs from the examples, the seeded modal models, the structure texts,
# the held uniform disturbance, the paths of the repository's files. Headers as
# "quell_test/NAME.hpp"; they include quell's public headers only.
add_library(quell_test_support STATIC modal_models.cpp thesis_models.cpp thesis_designs.cpp)
target_include_directories(quell_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quell_test_support PUBLIC quell::control quell::modal
                      PRIVATE quell::io quell::reduction quell_warnings)
