// Placeholder: the tests of five_dof_hinf.
#include <gtest/gtest.h>
