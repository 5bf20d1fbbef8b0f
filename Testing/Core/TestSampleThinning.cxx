// onePerCell: the first point of each grid cell, in index order.
#include "SampleThinning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>

using namespace tqm;

TEST(SampleThinning, KeepsTheFirstPointOfEveryCellInIndexOrder)
{
  // A 6 x 6 x 6 lattice of spacing 1 from 0.5 (shuffled) thinned by cells 2 wide: the grid starts
  // at the smallest point, so its cells are [0.5, 2.5), [2.5, 4.5) and [4.5, 6.5) a side (points on
  // their lower walls, exactly), which group the points as x / 2 rounded down does here: 27 cells
  // of 8 points each, and in each the point listed first survives.
  std::vector<Eigen::Vector3d> points;
  for (int x = 0; x < 6; ++x)
  {
    for (int y = 0; y < 6; ++y)
    {
      for (int z = 0; z < 6; ++z)
      {
        points.emplace_back(x + 0.5, y + 0.5, z + 0.5);
      }
    }
  }
  std::mt19937 random(11);
  std::shuffle(points.begin(), points.end(), random);
  const std::vector<Eigen::Vector3d> thinned = onePerCell(points, 2.0);
  ASSERT_EQ(thinned.size(), 27u);
  std::set<std::array<int, 3>> cells;
  size_t next = 0; // the kept points are a subsequence of the input
  for (const Eigen::Vector3d& p : thinned)
  {
    const std::array<int, 3> cell = {
      static_cast<int>(p.x() / 2.0), static_cast<int>(p.y() / 2.0), static_cast<int>(p.z() / 2.0)
    };
    EXPECT_TRUE(cells.insert(cell).second) << "two points of one cell";
    while (next < points.size() && points[next] != p)
    {
      // Every point skipped before p is of a cell already kept: p is its cell's first.
      const std::array<int, 3> skipped = { static_cast<int>(points[next].x() / 2.0),
        static_cast<int>(points[next].y() / 2.0),
        static_cast<int>(points[next].z() / 2.0) };
      EXPECT_TRUE(cells.count(skipped) && skipped != cell) << "a cell's later point kept";
      ++next;
    }
    ASSERT_LT(next, points.size()) << "a kept point out of order";
    ++next;
  }
}

TEST(SampleThinning, KeepsEveryPointWithoutASpacing)
{
  const std::vector<Eigen::Vector3d> points = { { 0, 0, 0 }, { 0, 0, 0 }, { 1, 2, 3 } };
  for (const double spacing : { 0.0, -1.0 })
  {
    EXPECT_EQ(onePerCell(points, spacing), points);
  }
  EXPECT_EQ(onePerCell(points, 0.5).size(), 2u); // the repeated point once
  EXPECT_TRUE(onePerCell({}, 1.0).empty());
  // A spacing far below what 21 bits a side can key merges no two distinct points.
  EXPECT_EQ(onePerCell(points, 1e-300).size(), 2u);
  const std::vector<Eigen::Vector3d> spread = { { 0, 0, 0 }, { 1e-6, 0, 0 }, { 1, 1, 1 } };
  EXPECT_EQ(onePerCell(spread, 1e-300), spread);
}
