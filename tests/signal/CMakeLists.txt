quell_test(test_signal SOURCES test_rms.cpp DEPENDS quell::signal)
