# Unit tests of the identification module.
quell_test(test_identification SOURCES test_era.cpp DEPENDS quell::identification quell::analysis)
