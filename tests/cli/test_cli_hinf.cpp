// Placeholder: the CLI tests of augw, hinfsyn, mixsyn.
#include "cli_fixture.hpp"
