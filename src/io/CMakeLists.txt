quell_module(io
  SOURCES
    atomic_file.cpp
    matrix_file.cpp
    mat_file.cpp
    json_file.cpp
    json_value.cpp
    model_file.cpp
    csv.cpp
    shortest_double.cpp
    mapped_file.cpp
    npy.cpp
    time_series_file.cpp
    text_file.cpp
    hdf5_file.cpp
  DEPENDS quell::lti nlohmann_json::nlohmann_json
  PRIVATE quell_matio)
