#include "CornerAngle.h"
#include "QuadCorners.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace tqm;

TEST(QuadCorners, MeasureCornersAsVtkMeshQualityDoes)
{
  // A unit square, a rhombus with 60 and 120 degree corners, an arrow (one reflex corner) and a
  // quad with two points made one, all in the xy-plane.
  const std::vector<Eigen::Vector3d> points{ { 0, 0, 0 },
    { 1, 0, 0 },
    { 1, 1, 0 },
    { 0, 1, 0 },
    { 0.5, std::sqrt(3.0) / 2.0, 0 },
    { 1.5, std::sqrt(3.0) / 2.0, 0 },
    { 0.5, 0.2, 0 } };
  const std::array<int, 4> square{ 0, 1, 2, 3 }, rhombus{ 0, 1, 5, 4 }, arrow{ 0, 1, 2, 6 };
  const std::array<int, 4> collapsed{ 0, 1, 1, 3 };
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();

  EXPECT_TRUE(quadVectorArea(points, square).isApprox(2.0 * up)); // twice the area, along +z
  for (int c = 0; c < 4; ++c)
  {
    EXPECT_NEAR(cornerScaledJacobian(points, square, c, up), 1.0, 1e-15);
    EXPECT_NEAR(cornerScaledJacobian(points, square, c, -up), -1.0, 1e-15);
    EXPECT_NEAR(cornerScaledJacobian(points, rhombus, c, up), std::sqrt(3.0) / 2.0, 1e-12);
  }
  EXPECT_NEAR(ownWorstCorner(points, square), 1.0, 1e-15);
  EXPECT_NEAR(worstCornerAgainst(points, square, -up), -1.0, 1e-15);
  // The arrow's corner at (0.5, 0.2) is reflex, 360 degrees less the angle between its sides: the
  // sine of that, negative; the quad is inverted against its own normal too.
  const Eigen::Vector3d a = points[0] - points[6], b = points[2] - points[6];
  const double between = std::acos(a.dot(b) / (a.norm() * b.norm()));
  EXPECT_NEAR(cornerScaledJacobian(points, arrow, 3, up), std::sin(2.0 * M_PI - between), 1e-12);
  EXPECT_LT(ownWorstCorner(points, arrow), 0.0);
  // A side of no length scores 0 at both its corners, not a number or a sign.
  EXPECT_EQ(cornerScaledJacobian(points, collapsed, 1, up), 0.0);
  EXPECT_EQ(cornerScaledJacobian(points, collapsed, 2, up), 0.0);
  EXPECT_EQ(ownWorstCorner(points, { 0, 0, 0, 0 }), 0.0);
}

TEST(QuadCorners, BendIsZeroForPlanarQuadsAndOverRightAngleOnlyForFoldedOnes)
{
  // A unit square, and a bow tie (0, 4, 5, 6): planar, its sides crossing.
  const std::vector<Eigen::Vector3d> points{ { 0, 0, 0 },
    { 1, 0, 0 },
    { 1, 1, 0 },
    { 0, 1, 0 },
    { 2, 0, 0 },
    { 0.5, 0.2, 0 },
    { 1.5, 0.2, 0 } };
  EXPECT_NEAR(quadBend(points, { 0, 1, 2, 3 }), 0.0, 1e-12);
  EXPECT_NEAR(quadBend(points, { 0, 4, 5, 6 }), 180.0, 1e-9);
  EXPECT_EQ(quadBend(points, { 0, 0, 0, 0 }), 0.0);
  // The diamond (0,0,0), (1,-1,0), (2,0,0), (1,1,0) with its last point turned about the diagonal
  // from the first to the third by t: the split along that diagonal bends by t, the other less,
  // and the bend grows with t but stays below 90 degrees (true of this square, not of long
  // kites).
  double before = 0.0;
  for (const double degrees : { 10.0, 30.0, 90.0, 150.0, 179.0 })
  {
    const double t = degrees * M_PI / 180.0;
    const std::vector<Eigen::Vector3d> diamond{
      { 0, 0, 0 }, { 1, -1, 0 }, { 2, 0, 0 }, { 1, std::cos(t), std::sin(t) }
    };
    const double bend = quadBend(diamond, { 0, 1, 2, 3 });
    EXPECT_GT(bend, before) << degrees;
    EXPECT_LE(bend, std::min(degrees, 90.0)) << degrees;
    before = bend;
  }
  EXPECT_GT(before, 89.9);
  // A quad wrapped over a thin wall: a side on each face of a wall 0.02 thick, crossed (a bow tie
  // seen along the wall). Its corners against its own normal all score about 0.1, so the scaled
  // Jacobian passes it; its bend does not.
  const std::vector<Eigen::Vector3d> wrapped{
    { 0, 0, 0.5 }, { 0, 1, 0.5 }, { 0.02, 1, 0.3 }, { 0.02, 0, 0.7 }
  };
  EXPECT_GT(ownWorstCorner(wrapped, { 0, 1, 2, 3 }), 0.09);
  EXPECT_GT(quadBend(wrapped, { 0, 1, 2, 3 }), 160.0);
}

TEST(CornerAngle, GradientMatchesFiniteDifferences)
{
  // The angle at p of (p, q, r), moved by central differences at q and at r, against
  // cornerAngleGradient; and at p, minus the sum of both. Corners of 30, 90 and 150 degrees in
  // space, and a flat one (zero gradient, by definition).
  const Eigen::Vector3d p(0.2, -0.1, 0.3);
  const double h = 1e-6;
  for (const double degrees : { 30.0, 90.0, 150.0 })
  {
    const double a = degrees * M_PI / 180.0;
    const Eigen::Vector3d q = p + Eigen::Vector3d(1.3, 0.2, -0.4);
    const Eigen::Vector3d axis = (q - p).normalized();
    const Eigen::Vector3d normal = axis.unitOrthogonal();
    const Eigen::Vector3d r = p + 0.7 * (std::cos(a) * axis + std::sin(a) * normal);
    ASSERT_NEAR(cornerAngle(p, q, r), a, 1e-12);
    const Eigen::Vector3d atQ = cornerAngleGradient(p, q, r), atR = cornerAngleGradient(p, r, q);
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
      EXPECT_NEAR((cornerAngle(p, q + e, r) - cornerAngle(p, q - e, r)) / (2 * h), atQ[k], 1e-7);
      EXPECT_NEAR((cornerAngle(p, q, r + e) - cornerAngle(p, q, r - e)) / (2 * h), atR[k], 1e-7);
      EXPECT_NEAR(
        (cornerAngle(p + e, q, r) - cornerAngle(p - e, q, r)) / (2 * h), -(atQ[k] + atR[k]), 1e-7);
    }
    EXPECT_NEAR(atQ.norm(), 1.0 / (q - p).norm(), 1e-12); // a unit turn over the side's length
  }
  EXPECT_TRUE(cornerAngleGradient(p, p + Eigen::Vector3d::UnitX(), p + 2 * Eigen::Vector3d::UnitX())
                .isZero());
  EXPECT_TRUE(cornerAngleGradient(p, p, p + Eigen::Vector3d::UnitY()).isZero());
}

TEST(QuadCorners, MeanEdgeLengthCountsEverySideOfEveryQuad)
{
  // A 2 x 1 rectangle and a unit square sharing its side x = 2: sides 2, 1, 2, 1 and 1, 1, 1, 1.
  const std::vector<Eigen::Vector3d> points = {
    { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 0, 1, 0 }, { 3, 0, 0 }, { 3, 1, 0 }
  };
  EXPECT_NEAR(meanEdgeLength(points, { { 0, 1, 2, 3 }, { 1, 4, 5, 2 } }), 10.0 / 8.0, 1e-15);
  EXPECT_EQ(meanEdgeLength(points, {}), 1.0);
}
