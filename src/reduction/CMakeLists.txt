# The reduction module (issue 4): Hankel singular values, balanced realization, rigid/oscillatory
# split, state elimination (truncation, matched DC gain), modal truncation, the BMDC pipeline.
quell_module(reduction
  SOURCES
    square_root.cpp
    balreal.cpp
    balred.cpp
    modred.cpp
    rigid_split.cpp
    reduction_order.cpp
    modal_truncation.cpp
    reduce.cpp
  DEPENDS quell::analysis)
