#include "ColumnBlocks.h"

#include <gtest/gtest.h>

namespace
{
TEST(ColumnBlocks, ActsAsTheMatrixOfItsBlocksSideBySide)
{
  // Blocks of 2, 1 and 3 columns against the 5 x 6 matrix they make: entries, columns, rows and
  // both products, to rounding.
  const Eigen::MatrixXd whole = Eigen::MatrixXd::Random(5, 6);
  tqm::ColumnBlocks blocks;
  EXPECT_EQ(blocks.cols(), 0);
  blocks.append(whole.leftCols(2));
  blocks.append(whole.middleCols(2, 1));
  blocks.append(whole.rightCols(3));
  ASSERT_EQ(blocks.rows(), 5);
  ASSERT_EQ(blocks.cols(), 6);
  EXPECT_EQ(blocks.lastBlock(), whole.rightCols(3));
  for (Eigen::Index c = 0; c < 6; ++c)
  {
    for (Eigen::Index i = 0; i < 5; ++i)
    {
      EXPECT_EQ(blocks(i, c), whole(i, c));
      EXPECT_EQ(blocks.column(c)[i], whole(i, c));
    }
  }
  EXPECT_EQ(blocks.row(3), whole.row(3));
  int visited = 0;
  blocks.forEachBlock([&](const Eigen::MatrixXd& B, Eigen::Index offset)
    { visited += B == whole.middleCols(offset, B.cols()); });
  EXPECT_EQ(visited, 3);

  const Eigen::MatrixXd R = Eigen::MatrixXd::Random(6, 4);
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(5, 4);
  const Eigen::MatrixXd expected = X - whole * R;
  blocks.subtractProductFrom(X, R);
  EXPECT_LT((X - expected).cwiseAbs().maxCoeff(), 1e-14);

  const Eigen::MatrixXd L = Eigen::MatrixXd::Random(5, 2), K = Eigen::MatrixXd::Random(2, 6);
  const Eigen::MatrixXd after = whole - L * K;
  blocks.subtract(L, K);
  for (Eigen::Index c = 0; c < 6; ++c)
  {
    for (Eigen::Index i = 0; i < 5; ++i)
    {
      EXPECT_NEAR(blocks(i, c), after(i, c), 1e-14);
    }
  }
  blocks.clear();
  EXPECT_EQ(blocks.cols(), 0);
  EXPECT_EQ(blocks.rows(), 0);
}
} // namespace
