quell_test(test_reduction
  SOURCES
    test_balreal.cpp
    test_modred.cpp
    test_rigid_split.cpp
    test_unstable_balred.cpp
    test_weighted_balred.cpp
    test_reduce.cpp
    test_balred_leading.cpp
  DEPENDS quell::reduction quell::modal quell::io quell_test_support)
