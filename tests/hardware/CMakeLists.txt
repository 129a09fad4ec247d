quell_test(test_hardware SOURCES test_placeholder.cpp DEPENDS quell::hardware)
