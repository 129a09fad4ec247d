// OpenBLAS's thread count set and read back (quell/linalg/blas_threads.hpp): the count a caller
// sets is the count it reads, and the count before is restored exactly (as quell.study.sweep does
// around a sweep). Without OpenBLAS both report that nothing was changed.
#include <gtest/gtest.h>

#include "quell/base/error.hpp"
#include "quell/linalg/blas_threads.hpp"

namespace quell {
namespace {

TEST(BlasThreads, SetThenReadBackThenRestore) {
  const int before = blas_threads();
  if (!set_blas_threads(1)) {
    EXPECT_EQ(before, 0);
    GTEST_SKIP() << "the BLAS linked is not OpenBLAS";
  }
  EXPECT_GE(before, 1);
  EXPECT_EQ(blas_threads(), 1);
  EXPECT_TRUE(set_blas_threads(before));
  EXPECT_EQ(blas_threads(), before);
}

TEST(BlasThreads, AThreadCountBelowOneIsRefused) {
  EXPECT_THROW((void)set_blas_threads(0), InvalidArgument);
}

}  // namespace
}  // namespace quell
