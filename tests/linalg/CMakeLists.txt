quell_test(test_linalg
  SOURCES
    test_lyap.cpp
    test_sylvester.cpp
    test_generalized_lyap.cpp
    test_care.cpp
    test_stable_invariant_subspace.cpp
    test_closed_loop_schur.cpp
    test_dare.cpp
    test_xerbla.cpp
    test_expm.cpp
    test_svd.cpp
    test_eigenvalues.cpp
    test_linf_norm_level_set.cpp
    test_block_diagonalization.cpp
    test_hinf_central_controller.cpp
    test_frequency_weighted_reduction.cpp
  DEPENDS quell::linalg)
