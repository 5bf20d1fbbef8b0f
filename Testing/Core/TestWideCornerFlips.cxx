// Edge flips of T on a plane quadrilateral a, b, c, d cut into two patches along a-c, the lower one
// (b, c, a) a sliver with a wide corner at b; and on that quadrilateral closed by a pyramid.
#include "WideCornerFlips.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace
{
constexpr double Degrees = M_PI / 180.0;

/// A surface of flat patches, each a triangle of T cut into n x n grid triangles, neighbours
/// sharing their grid points along their common side; T's vertices are the corners.
struct PatchedSurface
{
  tqm::EditableTriangleMesh Surface;
  tqm::BaseTriangulation T;
  std::vector<std::vector<int>> Paths;
  std::map<std::array<long, 3>, int> Vertex;

  int vertexAt(const Eigen::Vector3d& p)
  {
    const std::array<long, 3> key{
      std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6)
    };
    const auto it = this->Vertex.find(key);
    if (it != this->Vertex.end())
    {
      return it->second;
    }
    return this->Vertex[key] = this->Surface.addVertex(p);
  }

  void addPatch(const Eigen::Vector3d& A,
    const Eigen::Vector3d& B,
    const Eigen::Vector3d& C,
    int n,
    int patch)
  {
    const auto at = [&](int i, int j)
    { return this->vertexAt(A + (B - A) * i / double(n) + (C - A) * j / double(n)); };
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i + j < n; ++i)
      {
        this->Surface.addFace({ at(i, j), at(i + 1, j), at(i, j + 1) }, patch, 0);
        if (i + j + 1 < n)
        {
          this->Surface.addFace({ at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) }, patch, 0);
        }
      }
    }
  }

  PatchedSurface(const std::vector<Eigen::Vector3d>& corners,
    const std::vector<std::array<int, 3>>& triangles,
    int n = 8)
  {
    std::map<std::array<int, 2>, int> uses;
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      const auto& c = triangles[t];
      this->addPatch(corners[c[0]], corners[c[1]], corners[c[2]], n, static_cast<int>(t));
      for (int k = 0; k < 3; ++k)
      {
        ++uses[{ std::min(c[k], c[(k + 1) % 3]), std::max(c[k], c[(k + 1) % 3]) }];
      }
    }
    for (const Eigen::Vector3d& p : corners)
    {
      tqm::BaseVertex base;
      base.MeshVertex = this->vertexAt(p);
      this->T.Vertices.push_back(base);
    }
    this->T.Triangles = triangles;
    this->T.TriangleFace.assign(triangles.size(), 0);
    for (const auto& [edge, count] : uses) // in increasing order, as T keeps its edges
    {
      this->T.Edges.push_back(edge);
      this->T.EdgeFeature.push_back(-1);
      this->T.EdgeOnBoundary.push_back(count == 1);
      const Eigen::Vector3d P = corners[edge[0]], Q = corners[edge[1]];
      std::vector<int> path;
      for (int k = 0; k <= n; ++k)
      {
        path.push_back(this->vertexAt(P + (Q - P) * k / double(n)));
      }
      this->Paths.push_back(path);
    }
  }
};

/// a = 0, b = 1, c = 2, d = 3 in the plane z = 0, patches (b, c, a) and (a, c, d).
struct Quadrilateral : PatchedSurface
{
  Quadrilateral(const Eigen::Vector2d& a,
    const Eigen::Vector2d& b,
    const Eigen::Vector2d& c,
    const Eigen::Vector2d& d)
    : PatchedSurface({ { a.x(), a.y(), 0.0 },
                       { b.x(), b.y(), 0.0 },
                       { c.x(), c.y(), 0.0 },
                       { d.x(), d.y(), 0.0 } },
        { { 1, 2, 0 }, { 0, 2, 3 } })
  {
  }
};

std::vector<std::array<double, 3>> angles(const PatchedSurface& q)
{
  return tqm::patchCornerAngles(q.Surface.Positions, q.Surface.Faces, q.Surface.Region, q.T);
}
} // namespace

TEST(WideCornerFlips, SplitTheSliversWideCorner)
{
  // The corner at b: 2 atan(1 / 0.2) = 157 degrees; a and c merge 11 + 45 degrees.
  Quadrilateral q({ -1.0, 0.0 }, { 0.0, -0.2 }, { 1.0, 0.0 }, { 0.0, 1.0 });
  EXPECT_NEAR(angles(q)[0][0], 2.0 * std::atan(5.0), 1e-12);
  int flips = 0;
  ASSERT_TRUE(tqm::flipWideCorners(q.Surface, q.T, q.Paths, 150.0 * Degrees, flips).ok());
  EXPECT_EQ(flips, 1);
  const std::vector<std::array<int, 3>> triangles{ { 1, 2, 3 }, { 1, 3, 0 } };
  EXPECT_EQ(q.T.Triangles, triangles);
  const std::vector<std::array<int, 2>> edges{ { 0, 1 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  ASSERT_EQ(q.T.Edges, edges);
  EXPECT_EQ(q.T.EdgeOnBoundary, (std::vector<char>{ 1, 1, 1, 0, 1 }));
  EXPECT_EQ(q.T.TriangleFace, (std::vector<int>{ -1, -1 }));
  // The new path runs from b to d, and the plane map of the symmetric disk puts it on x = 0.
  const std::vector<int>& path = q.Paths[3];
  EXPECT_EQ(path.front(), q.T.Vertices[1].MeshVertex);
  EXPECT_EQ(path.back(), q.T.Vertices[3].MeshVertex);
  for (int v : path)
  {
    EXPECT_NEAR(q.Surface.Positions[v].x(), 0.0, 1e-9);
  }
  // (b, c, d) is the half x > 0, (b, d, a) the half x < 0; b's corner is split in two.
  for (int f = 0; f < q.Surface.faceCount(); ++f)
  {
    const auto& c = q.Surface.Faces[f];
    const double x =
      (q.Surface.Positions[c[0]] + q.Surface.Positions[c[1]] + q.Surface.Positions[c[2]]).x();
    EXPECT_EQ(q.Surface.Region[f], x > 0.0 ? 0 : 1) << "face " << f;
  }
  // Corners (b, c, d) and (b, d, a): b 79 degrees in each, c and a 11 + 45, d 45 in each.
  const auto after = angles(q);
  const double atB = 0.5 * M_PI - std::atan(0.2), merged = std::atan(0.2) + 0.25 * M_PI;
  const std::array<double, 3> expected[2] = { { atB, merged, 0.25 * M_PI },
    { atB, 0.25 * M_PI, merged } };
  for (int t = 0; t < 2; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(after[t][k], expected[t][k], 1e-9) << "triangle " << t << ", corner " << k;
    }
  }
}

TEST(WideCornerFlips, LeaveCurvesAndNarrowCornersAlone)
{
  const auto flips = [](PatchedSurface& q, double wideAngle)
  {
    int count = -1;
    EXPECT_TRUE(tqm::flipWideCorners(q.Surface, q.T, q.Paths, wideAngle * Degrees, count).ok());
    return count;
  };
  // The same sliver, its third edge a curve segment.
  Quadrilateral curve({ -1.0, 0.0 }, { 0.0, -0.2 }, { 1.0, 0.0 }, { 0.0, 1.0 });
  curve.T.EdgeFeature[1] = 0;
  EXPECT_EQ(flips(curve, 150.0), 0);
  // Below the angle given.
  Quadrilateral narrow({ -1.0, 0.0 }, { 0.0, -0.2 }, { 1.0, 0.0 }, { 0.0, 1.0 });
  EXPECT_EQ(flips(narrow, 160.0), 0);
  // d to the upper left: the corner merged at a, 11 + 117 = 128 degrees, would be less than 30
  // degrees narrower than b's 157 ...
  Quadrilateral margin({ -1.0, 0.0 }, { 0.0, -0.2 }, { 1.0, 0.0 }, { -2.53, 3.0 });
  EXPECT_EQ(flips(margin, 150.0), 0);
  EXPECT_EQ(margin.T.Triangles[0], (std::array<int, 3>{ 1, 2, 0 }));
  // ... or, with b's corner at 175 degrees, wider than 130: 2 + 135 degrees.
  Quadrilateral limit({ -1.0, 0.0 }, { 0.0, -0.04 }, { 1.0, 0.0 }, { -4.0, 3.0 });
  EXPECT_EQ(flips(limit, 150.0), 0);
  // Nearer, 2 + 124 degrees: flipped.
  Quadrilateral flipped({ -1.0, 0.0 }, { 0.0, -0.04 }, { 1.0, 0.0 }, { -3.0, 3.0 });
  EXPECT_EQ(flips(flipped, 150.0), 1);
}

TEST(WideCornerFlips, OnlyNextToCurves)
{
  // The quadrilateral closed by a pyramid below it (apex e = 4), one face of which, (d, c, e), is
  // split at its centre g = 5: a closed surface, no boundary. Its sliver is flipped only once a
  // curve ends at one of the four corners a, b, c, d; not for one elsewhere (e-g).
  const Eigen::Vector3d d(0.0, 1.0, 0.0), c(1.0, 0.0, 0.0), e(0.0, 0.4, -1.0);
  const std::vector<Eigen::Vector3d> corners{
    { -1.0, 0.0, 0.0 }, { 0.0, -0.2, 0.0 }, c, d, e, (c + d + e) / 3.0
  };
  const std::vector<std::array<int, 3>> triangles{ { 1, 2, 0 },
    { 0, 2, 3 },
    { 1, 0, 4 },
    { 2, 1, 4 },
    { 3, 2, 5 },
    { 2, 4, 5 },
    { 4, 3, 5 },
    { 0, 3, 4 } };
  const std::array<int, 2> none{ -1, -1 }, away{ 4, 5 }, atA{ 0, 4 };
  for (const auto& curve : { none, away, atA })
  {
    PatchedSurface closed(corners, triangles);
    ASSERT_EQ(std::count(closed.T.EdgeOnBoundary.begin(), closed.T.EdgeOnBoundary.end(), 1), 0);
    ASSERT_EQ(closed.T.eulerCharacteristic(), 2);
    if (curve[0] >= 0)
    {
      closed.T.EdgeFeature[closed.T.findEdge(curve[0], curve[1])] = 0;
    }
    const bool flipped = curve == atA;
    int flips = -1;
    ASSERT_TRUE(
      tqm::flipWideCorners(closed.Surface, closed.T, closed.Paths, 150.0 * Degrees, flips).ok());
    EXPECT_EQ(flips, flipped ? 1 : 0) << curve[0] << "-" << curve[1];
    EXPECT_EQ(closed.T.findEdge(1, 3) >= 0, flipped);
    EXPECT_EQ(closed.T.eulerCharacteristic(), 2);
    // The curve stays where it was, whatever the edges' new order.
    for (size_t k = 0; k < closed.T.Edges.size(); ++k)
    {
      EXPECT_EQ(closed.T.EdgeFeature[k] >= 0, curve[0] >= 0 && closed.T.Edges[k] == curve);
    }
  }
}
