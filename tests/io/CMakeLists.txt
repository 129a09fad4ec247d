# tests for io
quell_test(test_io
  SOURCES
    test_atomic_file.cpp
    test_json_value.cpp
    test_matrix_file.cpp
    test_model_file.cpp
    test_csv.cpp
    test_npy.cpp
    test_time_series_file.cpp
    test_utf8.cpp
    test_full_disk.cpp
    test_shortest_double.cpp
  DEPENDS quell::io quell_matio quell_test_support)
# The fixtures of tests/io/data (see its README), found without the environment of ctest.
target_compile_definitions(test_io PRIVATE QUELL_IO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
