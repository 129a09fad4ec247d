// Placeholder: the tests of augw.
#include <gtest/gtest.h>
