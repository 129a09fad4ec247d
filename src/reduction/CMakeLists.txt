# The reduction module (issue 4): modal Gramians, Hankel singular values, balanced realization,
# rigid/oscillatory split, balanced truncation, matched DC gain, modal truncation.
quell_module(reduction
  SOURCES
    placeholder.cpp
  DEPENDS quell::analysis)
