quell_test(test_lti SOURCES test_c2d.cpp test_interconnect.cpp test_delay.cpp test_d2c.cpp test_c2d_delay.cpp
           test_time_series.cpp DEPENDS quell::lti)
