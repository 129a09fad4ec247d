quell_test(test_robust
  SOURCES
    test_block_structure.cpp
    test_mussv.cpp
  DEPENDS quell::robust)
