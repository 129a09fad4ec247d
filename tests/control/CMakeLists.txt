quell_test(test_control
  SOURCES
    ../analysis/modal_models.cpp
    test_lqr.cpp
    test_lqe.cpp
    test_lqg.cpp
    test_cantilever_lqr.cpp
  DEPENDS quell::control quell::modal quell::reduction quell::simulation)
