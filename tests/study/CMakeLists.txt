quell_test(test_study SOURCES test_study.cpp DEPENDS quell::study quell_test_support)
