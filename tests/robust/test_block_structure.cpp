// Block structures in MATLAB's mussv notation: parsing (oracle: the notation's definition,
// MATLAB mussv documentation) and every error message.
#include <gtest/gtest.h>

#include "quell/base/error.hpp"
#include "quell/robust/block_structure.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

TEST(BlockStructure, ParsesTheThreeKindsOfBlock) {
  const BlockStructure blocks = parse_block_structure(" 2,3; 4,0 ;-2,0;1,1");
  ASSERT_EQ(blocks.size(), 4u);
  EXPECT_EQ(blocks[0].kind, BlockKind::full_complex);
  EXPECT_EQ(blocks[0].rows, 2);
  EXPECT_EQ(blocks[0].cols, 3);
  EXPECT_EQ(blocks[1].kind, BlockKind::repeated_complex);
  EXPECT_EQ(blocks[1].rows, 4);
  EXPECT_EQ(blocks[1].cols, 4);
  EXPECT_EQ(blocks[2].kind, BlockKind::repeated_real);
  EXPECT_EQ(blocks[2].rows, 2);
  EXPECT_EQ(blocks[3].kind, BlockKind::full_complex);
  // Δ is (2 + 4 + 2 + 1)×(3 + 4 + 2 + 1), M the transpose of that size.
  EXPECT_EQ(perturbation_rows(blocks), 9);
  EXPECT_EQ(perturbation_cols(blocks), 10);
  EXPECT_TRUE(has_real_blocks(blocks));
  EXPECT_EQ(to_string(blocks), "2,3;4,0;-2,0;1,1");
  EXPECT_NO_THROW(check_block_structure(blocks, 10, 9, "M"));
}

TEST(BlockStructure, BadTextIsOneClearMessage) {
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { parse_block_structure(" "); }),
            "block structure is empty (expected rows 'n,m' separated by ';')");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { parse_block_structure("1,1;x"); }),
            "block structure '1,1;x': row 2 is 'x', expected two integers 'n,m'");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { parse_block_structure("1,1;"); }),
            "block structure '1,1;': row 2 is '', expected two integers 'n,m'");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { parse_block_structure("0,2"); }),
            "block structure '0,2': row 1 '0,2' has 0 rows (expected n ≠ 0)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { parse_block_structure("2,-1"); }),
            "block structure '2,-1': row 1 '2,-1' has -1 columns (expected m ≥ 0)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { parse_block_structure("-2,2"); }),
            "block structure '-2,2': row 1 '-2,2' is a real block with 2 columns (a real block "
            "is '-n,0', a repeated real scalar)");
}

TEST(BlockStructure, SizeMismatchNamesBothSizes) {
  const BlockStructure blocks = parse_block_structure("2,3;-1,0");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { check_block_structure(blocks, 3, 3, "mussv: M"); }),
            "mussv: M is 3x3 but the block structure '2,3;-1,0' needs 4x3 (the sum of the "
            "blocks' columns × the sum of their rows)");
}

}  // namespace
}  // namespace quell
