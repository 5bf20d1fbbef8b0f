#include "MeanValueCache.h"
#include "MeanValueParametrization.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tqm;

namespace
{
struct Disk
{
  std::vector<Eigen::Vector3d> V;
  std::vector<std::array<int, 3>> F;
  std::vector<int> Boundary; ///< counter-clockwise
};

/// An n x n grid with its interior vertices moved off the lattice, lifted by height(x, y).
Disk jitteredGrid(int n, double (*height)(double, double))
{
  const test::MeshData g = test::grid(n);
  Disk d;
  for (int v = 0; v < g.V.rows(); ++v)
  {
    const int i = v % (n + 1), j = v / (n + 1);
    const bool inside = i > 0 && j > 0 && i < n && j < n;
    const double x = g.V(v, 0) + (inside ? 0.3 * std::sin(7.0 * v) : 0.0);
    const double y = g.V(v, 1) + (inside ? 0.3 * std::cos(5.0 * v) : 0.0);
    d.V.emplace_back(x, y, height(x, y));
  }
  for (int f = 0; f < g.F.rows(); ++f)
  {
    d.F.push_back({ g.F(f, 0), g.F(f, 1), g.F(f, 2) });
  }
  for (int i = 0; i < n; ++i) // bottom, right, top, left
  {
    d.Boundary.push_back(i);
  }
  for (int j = 0; j < n; ++j)
  {
    d.Boundary.push_back(n + (n + 1) * j);
  }
  for (int i = n; i > 0; --i)
  {
    d.Boundary.push_back(i + (n + 1) * n);
  }
  for (int j = n; j > 0; --j)
  {
    d.Boundary.push_back((n + 1) * j);
  }
  return d;
}

double flat(double, double)
{
  return 0.0;
}

double bowl(double x, double y)
{
  return 0.4 * ((x - 3.0) * (x - 3.0) + (y - 3.0) * (y - 3.0));
}
} // namespace

TEST(MeanValueParametrization, ReproducesAffineMapsOfPlanarDisks)
{
  // Mean value coordinates have linear precision: a planar disk whose boundary is moved by an
  // affine map has its interior moved by the same map.
  const Disk d = jitteredGrid(6, flat);
  Eigen::Matrix2d A;
  A << 0.7, -0.4, 0.2, 1.3;
  const Eigen::Vector2d t(2.0, -1.0);
  Eigen::MatrixX2d boundaryUV(d.Boundary.size(), 2);
  for (size_t k = 0; k < d.Boundary.size(); ++k)
  {
    boundaryUV.row(k) = (A * d.V[d.Boundary[k]].head<2>() + t).transpose();
  }
  Eigen::MatrixX2d UV;
  ASSERT_TRUE(meanValueParametrization(d.V, d.F, d.Boundary, boundaryUV, UV).ok());
  for (size_t v = 0; v < d.V.size(); ++v)
  {
    const Eigen::Vector2d expected = A * d.V[v].head<2>() + t;
    EXPECT_NEAR((UV.row(v).transpose() - expected).norm(), 0.0, 1e-10) << "vertex " << v;
  }
}

TEST(MeanValueParametrization, MapsACurvedDiskOntoACircleWithoutFolds)
{
  const Disk d = jitteredGrid(8, bowl);
  const int n = static_cast<int>(d.Boundary.size());
  Eigen::MatrixX2d circle(n, 2);
  for (int k = 0; k < n; ++k)
  {
    const double angle = 2.0 * 3.14159265358979323846 * k / n;
    circle.row(k) << std::cos(angle), std::sin(angle);
  }
  for (const EdgeWeights weights : { EdgeWeights::MeanValue, EdgeWeights::SymmetrizedMeanValue })
  {
    Eigen::MatrixX2d UV;
    ASSERT_TRUE(meanValueParametrization(d.V, d.F, d.Boundary, circle, UV, weights).ok());
    double area = 0.0;
    for (const auto& f : d.F)
    {
      const Eigen::Vector2d a = UV.row(f[0]), b = UV.row(f[1]), c = UV.row(f[2]);
      const double doubled = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      EXPECT_GT(doubled, 0.0);
      area += 0.5 * doubled;
    }
    // The images tile the inscribed polygon: their areas sum to its area.
    EXPECT_NEAR(area, 0.5 * n * std::sin(2.0 * 3.14159265358979323846 / n), 1e-12);
  }
}

TEST(MeanValueParametrization, ReportsVerticesThatDoNotReachTheBoundary)
{
  // Two triangles glued at an edge, one of them not touching the fixed vertices.
  const std::vector<Eigen::Vector3d> V = {
    { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 5, 5, 0 }, { 6, 5, 0 }, { 5, 6, 0 }
  };
  const std::vector<std::array<int, 3>> F = { { 0, 1, 2 }, { 3, 4, 5 } };
  Eigen::MatrixX2d boundaryUV(3, 2);
  boundaryUV << 0, 0, 1, 0, 0, 1;
  Eigen::MatrixX2d UV;
  EXPECT_FALSE(meanValueParametrization(V, F, { 0, 1, 2 }, boundaryUV, UV).ok());
}

TEST(MeanValueCache, GivesBackExactlyTheMapOfAnEqualInputOnly)
{
  const Disk d = jitteredGrid(6, bowl);
  Eigen::MatrixX2d square(d.Boundary.size(), 2);
  for (size_t k = 0; k < d.Boundary.size(); ++k)
  {
    square.row(k) = d.V[d.Boundary[k]].head<2>().transpose();
  }
  Eigen::MatrixX2d direct, first, again;
  ASSERT_TRUE(meanValueParametrization(d.V, d.F, d.Boundary, square, direct).ok());
  MeanValueCache cache;
  ASSERT_TRUE(cache.parametrize(d.V, d.F, d.Boundary, square, first, EdgeWeights::MeanValue).ok());
  ASSERT_TRUE(cache.parametrize(d.V, d.F, d.Boundary, square, again, EdgeWeights::MeanValue).ok());
  EXPECT_EQ(cache.misses(), 1);
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_TRUE(first == direct);
  EXPECT_TRUE(again == direct);
  // Other weights, a position one unit in the last place away: new maps.
  Eigen::MatrixX2d other;
  ASSERT_TRUE(
    cache.parametrize(d.V, d.F, d.Boundary, square, other, EdgeWeights::SymmetrizedMeanValue).ok());
  Disk moved = d;
  moved.V[10].z() = std::nextafter(moved.V[10].z(), 1e9);
  ASSERT_TRUE(
    cache.parametrize(moved.V, moved.F, moved.Boundary, square, other, EdgeWeights::MeanValue)
      .ok());
  EXPECT_EQ(cache.misses(), 3);
  // A map asked for in a build is kept for the next one, not longer.
  cache.nextBuild();
  ASSERT_TRUE(cache.parametrize(d.V, d.F, d.Boundary, square, again, EdgeWeights::MeanValue).ok());
  EXPECT_EQ(cache.hits(), 2);
  cache.nextBuild();
  cache.nextBuild();
  ASSERT_TRUE(cache.parametrize(d.V, d.F, d.Boundary, square, again, EdgeWeights::MeanValue).ok());
  EXPECT_EQ(cache.misses(), 4);
  EXPECT_TRUE(again == direct);
}
