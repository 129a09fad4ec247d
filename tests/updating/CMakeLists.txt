# Unit tests of the updating module.
quell_test(test_updating SOURCES test_eigenvalue_sensitivity.cpp test_model_updating.cpp
           test_update_targets.cpp
           DEPENDS quell::updating quell_test_support)
