quell_test(test_study SOURCES test_study.cpp test_robust_stage.cpp DEPENDS quell::study quell_test_support)
