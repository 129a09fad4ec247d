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
  DEPENDS quell::robust quell::signal quell_test_support)
