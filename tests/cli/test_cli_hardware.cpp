// Placeholder: the CLI tests of actuator and sensor.
#include "cli_fixture.hpp"
