quell_test(test_lti SOURCES test_c2d.cpp test_interconnect.cpp test_delay.cpp DEPENDS quell::lti)
