quell_test(test_simulation SOURCES test_lsim.cpp test_responses.cpp test_newmark.cpp test_compare_models.cpp test_sampled_controller.cpp DEPENDS quell::simulation)
