// Placeholder: the CLI tests of loop.
#include "cli_fixture.hpp"
