# The YAML reading shared by the file readers (parse_yaml, YamlReader).
quell_test(test_yaml_reader SOURCES test_yaml_reader.cpp DEPENDS quell::yaml)
