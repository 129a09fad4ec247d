# Unit tests of the schedule module (gain scheduling over a pose).
quell_test(test_schedule SOURCES test_schedule.cpp
           DEPENDS quell::schedule quell_test_support)
