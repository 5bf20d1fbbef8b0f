#include "ChebyshevCenter.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tqm;

namespace
{
/// x >= 0, y >= 0, x <= w, y <= h.
std::vector<HalfPlane> box(double w, double h)
{
  return { { Eigen::Vector2d(1, 0), 0.0 },
    { Eigen::Vector2d(0, 1), 0.0 },
    { Eigen::Vector2d(-1, 0), w },
    { Eigen::Vector2d(0, -1), h } };
}
} // namespace

TEST(ChebyshevCenter, CentreOfARectangleIsItsLargestCircle)
{
  Eigen::Vector2d center;
  double depth;
  // A 4 x 2 rectangle: the largest circle has radius 1, its centre anywhere on y = 1 between
  // x = 1 and x = 3.
  ASSERT_TRUE(chebyshevCenter(box(4, 2), center, depth));
  EXPECT_NEAR(depth, 1.0, 1e-12);
  EXPECT_NEAR(center.y(), 1.0, 1e-12);
  EXPECT_GE(center.x(), 1.0 - 1e-12);
  EXPECT_LE(center.x(), 3.0 + 1e-12);
}

TEST(ChebyshevCenter, IncircleOfATriangle)
{
  // The right triangle x >= 0, y >= 0, x + y <= 1: inradius (2 - sqrt 2) / 2 at (r, r).
  std::vector<HalfPlane> triangle = { { Eigen::Vector2d(1, 0), 0.0 },
    { Eigen::Vector2d(0, 1), 0.0 },
    { Eigen::Vector2d(-1, -1) / std::sqrt(2.0), 1.0 / std::sqrt(2.0) } };
  Eigen::Vector2d center;
  double depth;
  ASSERT_TRUE(chebyshevCenter(triangle, center, depth));
  const double r = (2.0 - std::sqrt(2.0)) / 2.0;
  EXPECT_NEAR(depth, r, 1e-12);
  EXPECT_NEAR(center.x(), r, 1e-12);
  EXPECT_NEAR(center.y(), r, 1e-12);
}

TEST(ChebyshevCenter, LeastViolationWhenEmpty)
{
  // x >= 1 and x <= -1 have no common point: the best place is x = 0, one unit outside both.
  std::vector<HalfPlane> planes = box(10, 10);
  for (HalfPlane& h : planes)
  {
    h.Offset = 5.0; // the box about the origin, x and y in [-5, 5]
  }
  planes.push_back({ Eigen::Vector2d(1, 0), -1.0 });
  planes.push_back({ Eigen::Vector2d(-1, 0), -1.0 });
  Eigen::Vector2d center;
  double depth;
  ASSERT_TRUE(chebyshevCenter(planes, center, depth));
  EXPECT_NEAR(depth, -1.0, 1e-12);
  EXPECT_NEAR(center.x(), 0.0, 1e-12);
}

TEST(ChebyshevCenter, NeedsThreeConstraintsMeetingInAPoint)
{
  Eigen::Vector2d center;
  double depth;
  EXPECT_FALSE(chebyshevCenter({ { Eigen::Vector2d(1, 0), 0.0 } }, center, depth));
  // Parallel lines only.
  EXPECT_FALSE(chebyshevCenter({ { Eigen::Vector2d(1, 0), 0.0 },
                                 { Eigen::Vector2d(-1, 0), 1.0 },
                                 { Eigen::Vector2d(1, 0), 2.0 } },
    center,
    depth));
}

TEST(ChebyshevCenter, ScalesWithItsConstraints)
{
  // The triangle above, and a constraint y <= r (2 - 1e-5), which passes the incircle's centre
  // 1e-5 of r nearer than its radius: the circle no longer fits, and the answer must be the same,
  // scaled, when the offsets are lengths in other units (a tolerance of 1e-12 in absolute terms
  // let the incircle stand once they were nanometres).
  const double r = (2.0 - std::sqrt(2.0)) / 2.0;
  const auto solve = [&](double s, Eigen::Vector2d& center, double& depth)
  {
    const std::vector<HalfPlane> planes = { { Eigen::Vector2d(1, 0), 0.0 },
      { Eigen::Vector2d(0, 1), 0.0 },
      { Eigen::Vector2d(-1, -1) / std::sqrt(2.0), s / std::sqrt(2.0) },
      { Eigen::Vector2d(0, -1), s * r * (2.0 - 1e-5) } };
    return chebyshevCenter(planes, center, depth);
  };
  Eigen::Vector2d center, small;
  double depth, smallDepth;
  ASSERT_TRUE(solve(1.0, center, depth));
  EXPECT_LT(depth, r * (1.0 - 1e-6)); // the fourth constraint holds it
  const double s = std::ldexp(1.0, -30);
  ASSERT_TRUE(solve(s, small, smallDepth));
  EXPECT_EQ(small.x(), s * center.x());
  EXPECT_EQ(small.y(), s * center.y());
  EXPECT_EQ(smallDepth, s * depth);
}
