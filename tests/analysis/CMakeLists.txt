quell_test(test_analysis
  SOURCES
    test_freqresp.cpp
    test_modal_frequency_response.cpp
    test_norms.cpp
    test_modal_hinf_norm.cpp
    test_poles.cpp
    test_gram.cpp
    test_descriptor.cpp
    test_delay_margin.cpp
    test_modal_solve.cpp
    test_allmargin.cpp
    test_diskmargin.cpp
    test_zero.cpp
    test_damp.cpp
  DEPENDS quell::analysis quell_test_support)
