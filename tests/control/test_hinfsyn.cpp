// Placeholder: the tests of hinfsyn.
#include <gtest/gtest.h>
