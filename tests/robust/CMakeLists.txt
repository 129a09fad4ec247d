quell_test(test_robust
  SOURCES
    test_block_structure.cpp
    test_mussv.cpp
    test_mussv_frequency.cpp
    test_uncertain_model.cpp
    test_robstab.cpp
    test_wcgain.cpp
  DEPENDS quell::robust)
