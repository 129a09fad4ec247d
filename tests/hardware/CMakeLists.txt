quell_test(test_hardware
  SOURCES
    test_stepper_motor.cpp
    test_motor_file.cpp
    test_sensor_chain.cpp
    test_shaker_verification.cpp
    test_hardware_loop.cpp
    test_feasible_design.cpp
    test_actuator_file.cpp
  DEPENDS quell::hardware quell::modal quell::reduction  # modal, reduction: the thesis plants
          quell_test_support)
target_compile_definitions(test_hardware PRIVATE QUELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
