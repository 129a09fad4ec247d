// Placeholder: the tests of the delay margin.
#include <gtest/gtest.h>
