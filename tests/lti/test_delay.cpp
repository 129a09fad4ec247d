// Placeholder: the tests of delays.
#include <gtest/gtest.h>
