quell_test(test_sweep SOURCES test_sweep_grid.cpp test_case_override.cpp test_result_store.cpp
                              test_run_sweep.cpp test_pose_sweep.cpp
           DEPENDS quell::sweep quell_sqlite3 quell_test_support)
