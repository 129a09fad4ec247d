quell_test(test_vibration SOURCES test_excitation.cpp test_iso8608.cpp test_transmissibility.cpp
           DEPENDS quell::vibration quell::modal)
