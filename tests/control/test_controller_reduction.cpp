// Placeholder: the tests of controller_reduction.
#include <gtest/gtest.h>
