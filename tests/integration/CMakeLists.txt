# Tests across modules: the thesis's model comparisons of sections 3.9–3.11.
quell_test(test_integration SOURCES test_thesis_comparison.cpp
           DEPENDS quell::reduction quell::simulation quell::modal quell_test_support)
