// Placeholder: the tests of makeweight.
#include <gtest/gtest.h>
