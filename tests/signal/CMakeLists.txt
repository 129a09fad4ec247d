quell_test(test_signal
  SOURCES test_rms.cpp test_window.cpp test_welch.cpp test_fft.cpp test_spectrum_peaks.cpp
          test_fir1.cpp test_filter.cpp
          test_data_handling.cpp
  DEPENDS quell::signal nlohmann_json::nlohmann_json)
# The stored reference files (tests/signal/data/README.md says where each comes from).
target_compile_definitions(test_signal PRIVATE QUELL_SIGNAL_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
