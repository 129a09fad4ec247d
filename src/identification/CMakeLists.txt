# The identification module (issue 22): models from measurements — the eigensystem realization
# algorithm from Markov parameters, subspace identification (N4SID, MOESP) from input-output
# records.
quell_module(identification
  SOURCES
    era.cpp
    n4sid.cpp
  DEPENDS quell::lti)
