quell_test(test_reduction SOURCES test_placeholder.cpp DEPENDS quell::reduction)
