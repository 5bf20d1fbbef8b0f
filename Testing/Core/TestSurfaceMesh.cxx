#include "SurfaceMesh.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <limits>

using namespace tqm;

TEST(SurfaceMesh, GridHasOneBoundaryLoopAndEulerCharacteristicOne)
{
  const SurfaceMesh mesh = test::buildMesh(test::grid(4));
  EXPECT_EQ(mesh.eulerCharacteristic(), 1);
  ASSERT_EQ(mesh.boundaryLoops().size(), 1u);
  EXPECT_EQ(mesh.boundaryLoops()[0].size(), 16u);
  EXPECT_TRUE(mesh.orientedConsistently());
  EXPECT_EQ(mesh.componentCount(), 1);
  // Consecutive loop vertices are joined by boundary edges.
  const auto& loop = mesh.boundaryLoops()[0];
  for (size_t i = 0; i < loop.size(); ++i)
  {
    const int e = mesh.findEdge(loop[i], loop[(i + 1) % loop.size()]);
    ASSERT_GE(e, 0);
    EXPECT_TRUE(mesh.isBoundaryEdge(e));
  }
}

TEST(SurfaceMesh, SphereIsClosedWithEulerCharacteristicTwo)
{
  const SurfaceMesh mesh = test::buildMesh(test::icosphere(2));
  EXPECT_EQ(mesh.eulerCharacteristic(), 2);
  EXPECT_TRUE(mesh.boundaryLoops().empty());
  EXPECT_TRUE(mesh.orientedConsistently());
}

TEST(SurfaceMesh, DetectsInconsistentOrientation)
{
  test::MeshData data = test::grid(2);
  data.F.row(0) = Eigen::RowVector3i(data.F(0, 0), data.F(0, 2), data.F(0, 1));
  const SurfaceMesh mesh = test::buildMesh(data);
  EXPECT_FALSE(mesh.orientedConsistently());
  // The message names the turned triangle, a neighbour and their edge.
  ASSERT_GE(mesh.misorientedEdge(), 0);
  const auto& ends = mesh.edgeVertices(mesh.misorientedEdge());
  EXPECT_EQ(mesh.describeMisorientation(),
    "triangles 0 and " + std::to_string(mesh.edgeFaces(mesh.misorientedEdge())[1]) +
      " run through their edge (" + std::to_string(ends[0]) + ", " + std::to_string(ends[1]) +
      ") the same way");
  EXPECT_TRUE(test::buildMesh(test::grid(2)).describeMisorientation().empty());
}

TEST(SurfaceMesh, RejectsNonManifoldEdges)
{
  test::MeshData data = test::grid(1);
  data.V.conservativeResize(5, 3);
  data.V.row(4) << 0.5, 0.5, 1.0;
  data.F.conservativeResize(3, 3);
  data.F.row(2) << 0, 3, 4; // a third face on the diagonal (0, 3)
  SurfaceMesh mesh;
  const Status st = SurfaceMesh::build(data.V, data.F, mesh);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("non-manifold edge (0, 3)"), std::string::npos) << st.message();
}

TEST(SurfaceMesh, FindsVerticesWhereSheetsTouch)
{
  // Two grids, the second's corner moved onto the first's corner vertex 0: one vertex, two fans.
  const test::MeshData one = test::grid(2);
  test::MeshData two;
  two.V.resize(2 * one.V.rows() - 1, 3);
  two.V.topRows(one.V.rows()) = one.V;
  two.V.bottomRows(one.V.rows() - 1) = -one.V.bottomRows(one.V.rows() - 1); // the mirror image
  two.V.bottomRows(one.V.rows() - 1).col(2).array() += 1.0; // and above, apart but at vertex 0
  two.F.resize(2 * one.F.rows(), 3);
  two.F.topRows(one.F.rows()) = one.F;
  for (Eigen::Index f = 0; f < one.F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int v = one.F(f, c);
      two.F(one.F.rows() + f, c) = v == 0 ? 0 : v + static_cast<int>(one.V.rows()) - 1;
    }
  }
  SurfaceMesh mesh;
  ASSERT_TRUE(SurfaceMesh::build(two.V, two.F, mesh).ok()); // every edge has one or two faces
  const Status st = mesh.checkManifoldVertices();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("vertex 0 is not manifold: its 4 triangles form more than one fan"),
    std::string::npos)
    << st.message();
  // A closed surface, and an open one whose boundary vertices have half-disks, pass.
  EXPECT_TRUE(test::buildMesh(test::icosphere(2)).checkManifoldVertices().ok());
  EXPECT_TRUE(test::buildMesh(test::grid(3)).checkManifoldVertices().ok());
}

TEST(SurfaceMesh, RejectsDegenerateFacesAndUnreferencedVertices)
{
  test::MeshData data = test::grid(1);
  data.F(1, 2) = data.F(1, 0);
  SurfaceMesh mesh;
  Status st = SurfaceMesh::build(data.V, data.F, mesh);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("triangle 1 is degenerate"), std::string::npos) << st.message();

  data = test::grid(1);
  data.V.conservativeResize(5, 3);
  data.V.row(4) << 9, 9, 9;
  st = SurfaceMesh::build(data.V, data.F, mesh);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("vertex 4 is not used"), std::string::npos) << st.message();

  data = test::grid(1);
  data.F(0, 1) = 7;
  st = SurfaceMesh::build(data.V, data.F, mesh);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("triangle 0 refers to vertex 7"), std::string::npos) << st.message();
}

TEST(SurfaceMesh, BoundaryLoopsCloseOnMeshesThatAreNotOriented)
{
  test::MeshData data = test::grid(3);
  for (int f = 0; f < data.F.rows(); f += 3)
  {
    data.F.row(f) = Eigen::RowVector3i(data.F(f, 0), data.F(f, 2), data.F(f, 1));
  }
  const SurfaceMesh mesh = test::buildMesh(data);
  EXPECT_FALSE(mesh.orientedConsistently());
  ASSERT_EQ(mesh.boundaryLoops().size(), 1u);
  const auto& loop = mesh.boundaryLoops()[0];
  ASSERT_EQ(loop.size(), 12u);
  for (size_t i = 0; i < loop.size(); ++i)
  {
    const int e = mesh.findEdge(loop[i], loop[(i + 1) % loop.size()]);
    ASSERT_GE(e, 0);
    EXPECT_TRUE(mesh.isBoundaryEdge(e));
  }
}

TEST(SurfaceMesh, TwoHolesGiveTwoLoops)
{
  // A 5 x 5 grid with two interior squares removed: three loops (the outer one and two holes).
  test::MeshData data = test::grid(5);
  std::vector<int> keep;
  for (int f = 0; f < data.F.rows(); ++f)
  {
    const int square = f / 2;
    if (square != 6 && square != 18)
    {
      keep.push_back(f);
    }
  }
  Eigen::MatrixX3i F(static_cast<int>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i)
  {
    F.row(static_cast<int>(i)) = data.F.row(keep[i]);
  }
  data.F = F;
  const SurfaceMesh mesh = test::buildMesh(data);
  ASSERT_EQ(mesh.boundaryLoops().size(), 3u);
  size_t total = 0;
  for (const auto& loop : mesh.boundaryLoops())
  {
    total += loop.size();
  }
  EXPECT_EQ(total, 20u + 4u + 4u);
  EXPECT_EQ(mesh.eulerCharacteristic(), -1);
}

TEST(SurfaceMesh, RejectsNonFiniteCoordinates)
{
  test::MeshData data = test::grid(1);
  data.V(2, 1) = std::numeric_limits<double>::quiet_NaN();
  SurfaceMesh mesh;
  const Status st = SurfaceMesh::build(data.V, data.F, mesh);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(
    st.message().find("vertex 2 has a coordinate that is not a finite number"), std::string::npos)
    << st.message();
}
