// Placeholder: the CLI tests of welch, tfestimate, fft, fir, filter, filtfilt.
#include "cli_fixture.hpp"
