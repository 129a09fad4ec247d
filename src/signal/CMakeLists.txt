# The signal module (issues 4, 6): RMS and the normalized RMS difference of thesis eq. 3-47.
quell_module(signal
  SOURCES
    rms.cpp
  DEPENDS quell::base)
