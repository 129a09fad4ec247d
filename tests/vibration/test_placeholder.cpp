// Placeholder: replaced by the vibration tests.
#include <gtest/gtest.h>
