// Modal assurance criterion and mode pairing. Oracles: the definition worked by hand, the
// invariance of MAC under scaling of a shape, and for the pairing a brute force over every
// permutation.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "quell/base/error.hpp"
#include "quell/modal/modal_assurance.hpp"

namespace quell {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kRoundingTol = 1e-14;

// Oracle: MAC((1, 0), (1, 1)) = 1²/(1·2) = 1/2, MAC((1, 0), (0, 1)) = 0, and a shape against
// itself times −3 or times the complex 2 − i is 1.
TEST(ModalAssurance, EqualsTheDefinitionWorkedByHand) {
  Matrix a(2, 2), b(2, 2);
  a << 1, 0, 0, 1;
  b << 1, 0, 1, 1;
  const Matrix mac = modal_assurance(a, b);
  EXPECT_NEAR(mac(0, 0), 0.5, kRoundingTol);  // (1,0) vs (1,1)
  EXPECT_NEAR(mac(0, 1), 0.0, kRoundingTol);  // (1,0) vs (0,1)
  EXPECT_NEAR(mac(1, 0), 0.5, kRoundingTol);
  EXPECT_NEAR(mac(1, 1), 1.0, kRoundingTol);
  ComplexMatrix shape(3, 1);
  shape << Complex(1, 2), Complex(-0.5, 0), Complex(0, 3);
  EXPECT_NEAR(modal_assurance(shape, Complex(2, -1) * shape)(0, 0), 1.0, kRoundingTol);
  EXPECT_NEAR(modal_assurance(a.col(0), Matrix(-3.0 * a.col(0)))(0, 0), 1.0, kRoundingTol);
}

// Oracle: modes that swap order between two poses (a frequency crossing) pair with their own
// shapes, and a mode of one set without a partner in the other stays unpaired.
TEST(ModalAssurance, PairsModesAcrossAFrequencyCrossing) {
  Matrix before = Matrix::Identity(4, 3);
  before(3, 0) = 0.2;
  Matrix after(4, 2);  // modes 2 and 1 of `before`, in that order, slightly changed
  after.col(0) = before.col(1) + 0.05 * Matrix::Ones(4, 1);
  after.col(1) = before.col(0) - 0.05 * Matrix::Ones(4, 1);
  EXPECT_THAT(pair_modes(modal_assurance(before, after)), ElementsAre(1, 0, -1));
}

// Oracle: the total of the two pairs, 0.8 + 0.85, beats the greedy choice of the largest entry
// first (0.9, which leaves 0.1); and a threshold above a pair's MAC drops it.
TEST(ModalAssurance, PairingMaximizesTheTotalNotTheLargestEntry) {
  Matrix mac(2, 2);
  mac << 0.9, 0.8, 0.85, 0.1;
  EXPECT_THAT(pair_modes(mac, 0.0), ElementsAre(1, 0));
  EXPECT_THAT(pair_modes(mac, 0.82), ElementsAre(-1, 0));
}

// Oracle: the largest total over all 7! permutations, on seeded random MAC-like matrices, square
// and with more columns than rows.
TEST(ModalAssurance, PairingEqualsABruteForceOverEveryPermutation) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Index rows = trial % 2 == 0 ? 7 : 5, cols = 7;
    const Matrix mac = Matrix::NullaryExpr(rows, cols, [&] { return uniform(rng); });
    const std::vector<int> paired = pair_modes(mac, 0.0);
    double total = 0.0;
    for (Eigen::Index i = 0; i < rows; ++i) total += mac(i, paired[std::size_t(i)]);
    std::vector<int> order(static_cast<std::size_t>(cols));
    std::iota(order.begin(), order.end(), 0);
    double best = 0.0;
    do {
      double sum = 0.0;
      for (Eigen::Index i = 0; i < rows; ++i) sum += mac(i, order[std::size_t(i)]);
      best = std::max(best, sum);
    } while (std::next_permutation(order.begin(), order.end()));
    EXPECT_NEAR(total, best, 1e-12) << "trial " << trial;
    std::vector<int> sorted = paired;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "one-to-one";
  }
}

// Oracle: the contract in modal_assurance.hpp.
TEST(ModalAssurance, BadInputNamesWhatIsWrong) {
  EXPECT_THAT([] { modal_assurance(Matrix(Matrix::Ones(3, 1)), Matrix(Matrix::Ones(2, 1))); },
              ThrowsMessage<InvalidArgument>(HasSubstr("same rows (DOFs), got 3 and 2")));
  EXPECT_THAT([] { modal_assurance(Matrix(Matrix::Ones(2, 2)), Matrix(Matrix::Zero(2, 1))); },
              ThrowsMessage<InvalidArgument>(HasSubstr("shape 1 of b is zero")));
  EXPECT_THAT([] { pair_modes(Matrix::Constant(1, 1, 1.5)); },
              ThrowsMessage<InvalidArgument>(HasSubstr("in [0, 1]")));
  EXPECT_THAT([] { pair_modes(Matrix::Ones(1, 1), 2.0); },
              ThrowsMessage<InvalidArgument>(HasSubstr("threshold must be in [0, 1], got 2")));
}

}  // namespace
}  // namespace quell
