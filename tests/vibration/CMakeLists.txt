quell_test(test_vibration SOURCES test_placeholder.cpp DEPENDS quell::vibration)
