# Unit tests of the identification module.
quell_test(test_identification SOURCES test_era.cpp test_n4sid.cpp test_modal_parameters.cpp
           test_stabilization_diagram.cpp test_vector_fitting.cpp test_frequency_response_table.cpp
           DEPENDS quell::identification quell::analysis quell::simulation quell::signal)
# The order texts of quell ident (--order) and modes (--orders), a small binary.
quell_test(test_model_order_text SOURCES test_model_order_text.cpp DEPENDS quell::identification)
