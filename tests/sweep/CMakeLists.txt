quell_test(test_sweep SOURCES test_sweep_grid.cpp test_case_override.cpp test_result_store.cpp
                              test_run_sweep.cpp test_pose_sweep.cpp
                              test_sweep_quantity.cpp test_hdf5_export.cpp
           DEPENDS quell::sweep quell_sqlite3 quell_matio quell_test_support)
