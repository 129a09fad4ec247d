# The hardware module (issue 7): stepper-motor actuators with their measured torque envelope and
# gear, the accelerometer / charge amplifier / resistor network / ADC sensor chain.
quell_module(hardware
  SOURCES
    placeholder.cpp
  DEPENDS quell::simulation
  PRIVATE yaml-cpp)
