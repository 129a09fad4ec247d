// Placeholder: the tests of two_link_hinf.
#include <gtest/gtest.h>
