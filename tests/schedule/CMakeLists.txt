# Unit tests of the schedule module (gain scheduling over a pose).
quell_test(test_schedule SOURCES test_schedule.cpp test_moving_loop.cpp test_schedule_grid.cpp
           test_schedule_file.cpp test_scheduled_codegen.cpp
           DEPENDS quell::schedule quell::codegen quell::simulation quell::vibration quell_test_support)
