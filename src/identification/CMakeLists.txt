# The identification module (issue 22): models from measurements — the eigensystem realization
# algorithm from Markov parameters, subspace identification (N4SID, MOESP) from input-output
# records, vector fitting of frequency responses.
quell_module(identification
  SOURCES
    era.cpp
    n4sid.cpp
    modal_parameters.cpp
    stabilization_diagram.cpp
    vector_fitting.cpp
    measured_experiments.cpp
    frequency_response_table.cpp
    model_order_text.cpp
  DEPENDS quell::lti quell::modal quell::signal)
