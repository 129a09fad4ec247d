// Placeholder: the CLI tests of excite, transmissibility.
#include "cli_fixture.hpp"
