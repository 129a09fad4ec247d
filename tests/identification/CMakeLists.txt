# Unit tests of the identification module.
quell_test(test_identification SOURCES test_era.cpp test_n4sid.cpp
           DEPENDS quell::identification quell::analysis quell::simulation)
