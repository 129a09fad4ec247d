# The modal module (issues 3, 4): generalized eigenproblem, mass normalization, rigid-body modes,
# ModalModel; plant specs, second-order and modal state-space models.
quell_module(modal
  SOURCES
    modal_model.cpp
    rigid_basis.cpp
    dense_eigenpairs.cpp
    sparse_eigenpairs.cpp
    modal_analysis.cpp
    mode_classification.cpp
    convergence.cpp
    modal_table.cpp
    calculix_import.cpp
    cholmod_factor.cpp
    modal_damping.cpp
    plant_spec.cpp
    second_order_model.cpp
    modal_state_space.cpp
    participation.cpp
    plant_rows.cpp
    modal_assurance.cpp
    mode_tracking.cpp
  DEPENDS quell::fem quell::lti
  PRIVATE Spectra::Spectra SuiteSparse::CHOLMOD)
