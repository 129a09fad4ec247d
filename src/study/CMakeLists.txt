# The study module (issue 17): a case file read into a typed StudySpec and run stage by stage
# (model, identification, reduction, comparison, controller, vibration, hardware, robust) into one
# StudyResult, without writing files (the report module writes them).
quell_module(study
  SOURCES
    case_reader.cpp
    weight_spec.cpp
    model_spec.cpp
    model_stage.cpp
    reduction_stage.cpp
    comparison_stage.cpp
    control_plant.cpp
    disturbance_series.cpp
    controller_stage.cpp
    vibration_stage.cpp
    hardware_stage.cpp
    identify_stage.cpp
    run_study.cpp
    robust_stage.cpp
    histogram.cpp
  DEPENDS quell::hardware quell::modal quell::reduction quell::control quell::vibration
          quell::simulation quell::io quell::identification quell::robust
  PRIVATE quell::yaml)
