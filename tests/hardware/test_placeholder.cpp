// Placeholder: replaced by the hardware tests.
#include <gtest/gtest.h>
