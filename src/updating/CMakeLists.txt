# The updating module (issue 20): structure parameters fitted to target frequencies (FE model
# updating by the sensitivity method) on Ceres Solver, with the eigenvalue sensitivities.
quell_module(updating
  SOURCES
    eigenvalue_sensitivity.cpp
    update_targets_file.cpp
    target_matcher.cpp
    model_updating.cpp
    parameter_bounds_text.cpp
  DEPENDS quell::modal
  PRIVATE quell::yaml quell_ceres)
