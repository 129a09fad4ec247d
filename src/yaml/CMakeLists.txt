# The yaml module: reading YAML input files (structures, motors, sensors, case files) with
# messages that name file, line, column and field, and nearest-name suggestions.
quell_module(yaml
  SOURCES
    nearest_name.cpp
    yaml_reader.cpp
  DEPENDS quell::base quell_yaml_cpp)
