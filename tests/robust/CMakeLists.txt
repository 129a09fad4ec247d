quell_test(test_robust
  SOURCES
    test_block_structure.cpp
    test_mussv.cpp
    test_mussv_frequency.cpp
    test_uncertain_model.cpp
    test_robstab.cpp
    test_wcgain.cpp
    test_musyn.cpp
    test_monte_carlo.cpp
    test_two_link_robust.cpp
    test_two_link_mu_design.cpp
    test_roll_off_plant_pbh.cpp
    test_loop_delay.cpp
    test_mu_interval_bound.cpp
    test_ucover.cpp
    test_multi_model_design.cpp
    test_uncertain_model_array.cpp
  DEPENDS quell::robust quell::signal quell_test_support)

# The 5-DOF arm under uncertainty (issue 19): its own binary, the analyses of the full 58-state
# plant are the slowest robust tests.
quell_test(test_robust_five_dof
  SOURCES
    test_five_dof_robust.cpp
    test_five_dof_mu_design.cpp
  DEPENDS quell::robust quell::signal quell_test_support)
