# The identification module (issue 22): models from measurements — the eigensystem realization
# algorithm from Markov parameters.
quell_module(identification
  SOURCES
    era.cpp
  DEPENDS quell::lti)
