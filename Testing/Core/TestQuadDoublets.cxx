// Removing doublets: the two quads of an interior point of valence 2 merged into one, the points
// and quads renumbered, or, at a held point, an edge rotated so that it gets a third; the mesh
// still conforming, oriented and of the same Euler characteristic; boundary points left alone.
#include "QuadDoublets.h"

#include "TestMeshes.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

namespace
{
using tqm::QuadMesh;

/// A 3 x 3 grid of unit quads whose middle quad (a, b, c, d) is split at its centre v into the
/// doublet (v, a, b, c), (v, c, d, a). v is point 0, the grid's points 1..16 (row by row); point
/// k's base vertex is 100 + k, quad q's triangle of T is q. v lies off the square's diagonal a-c,
/// so the first quad is reflex there (the templates' doublets are often folded).
QuadMesh gridWithDoublet()
{
  QuadMesh mesh;
  mesh.Points.emplace_back(1.6, 1.4, 0.0);
  for (int j = 0; j < 4; ++j)
  {
    for (int i = 0; i < 4; ++i)
    {
      mesh.Points.emplace_back(i, j, 0.0);
    }
  }
  const auto at = [](int i, int j) { return 1 + 4 * j + i; };
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (i == 1 && j == 1)
      {
        mesh.Quads.push_back({ 0, at(1, 1), at(2, 1), at(2, 2) });
        mesh.Quads.push_back({ 0, at(2, 2), at(1, 2), at(1, 1) });
      }
      else
      {
        mesh.Quads.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) });
      }
    }
  }
  for (size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    mesh.QuadTriangle.push_back(static_cast<int>(q));
    mesh.QuadTemplateType.push_back(tqm::TemplateType::Regular);
    mesh.QuadTemplate.push_back(static_cast<int>(q));
  }
  for (size_t v = 0; v < mesh.Points.size(); ++v)
  {
    mesh.PointCurve.push_back(-1);
    mesh.PointBaseVertex.push_back(100 + static_cast<int>(v));
  }
  return mesh;
}

/// V - E + F, and whether the mesh is oriented and manifold (see quadMeshEulerCharacteristic).
int eulerCharacteristic(const QuadMesh& mesh, bool& oriented)
{
  return tqm::test::quadMeshEulerCharacteristic(
    static_cast<int>(mesh.Points.size()), mesh.Quads, oriented);
}
} // namespace

TEST(QuadDoublets, MergesTheTwoQuadsOfADoublet)
{
  QuadMesh mesh = gridWithDoublet();
  bool oriented = false;
  ASSERT_EQ(eulerCharacteristic(mesh, oriented), 1);
  ASSERT_TRUE(oriented);
  // The grid's boundary points with two quads are not doublets.
  const tqm::DoubletReport report =
    tqm::removeDoublets(mesh, std::vector<char>(mesh.Points.size(), 0));
  EXPECT_EQ(report.Merged, 1);
  EXPECT_EQ(report.Rotated, 0);
  ASSERT_EQ(mesh.Points.size(), 16u);
  ASSERT_EQ(mesh.Quads.size(), 9u);
  EXPECT_EQ(eulerCharacteristic(mesh, oriented), 1);
  EXPECT_TRUE(oriented);
  // The points keep their order and data, one lower; the merged quad is the grid's middle one
  // (from its point (1, 1): points 6, 7, 11, 10, now 5, 6, 10, 9) with the first quad's data.
  ASSERT_EQ(mesh.PointBaseVertex.size(), 16u);
  for (int v = 0; v < 16; ++v)
  {
    EXPECT_EQ(mesh.PointBaseVertex[v], 101 + v);
    EXPECT_EQ(mesh.Points[v], Eigen::Vector3d(v % 4, v / 4, 0.0));
  }
  const std::array<int, 4> middle{ 5, 6, 10, 9 };
  EXPECT_EQ(mesh.Quads[4], middle);
  EXPECT_EQ(mesh.QuadTriangle[4], 4);
  EXPECT_EQ(mesh.QuadTriangle[5], 6); // the quads after the dropped one move up
  EXPECT_EQ(mesh.QuadTemplate.size(), 9u);
  EXPECT_EQ(mesh.QuadTemplateType.size(), 9u);
}

TEST(QuadDoublets, GivesAHeldPointAThirdEdge)
{
  // The doublet's point held: one of the four grid edges of its two quads away from it (those of
  // the middle square) is rotated, so the point keeps its place and gets three quads.
  QuadMesh mesh = gridWithDoublet();
  mesh.PointBaseVertex.assign(mesh.Points.size(), -1); // only v is a base vertex (a user's site)
  mesh.PointBaseVertex[0] = 7;
  const QuadMesh before = mesh;
  std::vector<char> held(mesh.Points.size(), 0);
  held[0] = 1;
  const tqm::DoubletReport report = tqm::removeDoublets(mesh, held);
  EXPECT_EQ(report.Merged, 0);
  EXPECT_EQ(report.Rotated, 1);
  EXPECT_EQ(mesh.Points, before.Points);
  ASSERT_EQ(mesh.Quads.size(), before.Quads.size());
  int around = 0, changed = 0;
  for (size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    around += std::count(mesh.Quads[q].begin(), mesh.Quads[q].end(), 0);
    changed += mesh.Quads[q] != before.Quads[q];
  }
  EXPECT_EQ(around, 3);
  EXPECT_EQ(changed, 2);
  bool oriented = false;
  EXPECT_EQ(eulerCharacteristic(mesh, oriented), 1);
  EXPECT_TRUE(oriented);
  // The rotation betters the worst corner: the reflex one is gone, and none is folded (the
  // point that lost the rotated edge has a straight corner, for stage 4 to even out).
  for (const auto& q : mesh.Quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      const Eigen::Vector3d& p = mesh.Points[q[c]];
      const Eigen::Vector3d e1 = mesh.Points[q[(c + 1) % 4]] - p;
      const Eigen::Vector3d e2 = mesh.Points[q[(c + 3) % 4]] - p;
      EXPECT_GE(e1.cross(e2).z(), -1e-12);
    }
  }
}

TEST(QuadDoublets, NeverRotatesACurvesEdge)
{
  // Every edge of the doublet's quads away from its point joins two curve points: the point
  // stays a doublet.
  QuadMesh mesh = gridWithDoublet();
  mesh.PointBaseVertex.assign(mesh.Points.size(), -1);
  for (int v : { 6, 7, 10, 11 }) // the middle square's corners
  {
    mesh.PointCurve[v] = 0;
  }
  std::vector<char> held(mesh.Points.size(), 0);
  held[0] = 1;
  const QuadMesh before = mesh;
  const tqm::DoubletReport report = tqm::removeDoublets(mesh, held);
  EXPECT_EQ(report.Merged, 0);
  EXPECT_EQ(report.Rotated, 0);
  EXPECT_EQ(mesh.Quads, before.Quads);
}
