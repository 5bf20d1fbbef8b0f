#include "LinearSubdivision.h"
#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace tqm;

namespace
{
double area(const SurfaceMesh& mesh)
{
  double total = 0.0;
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    const Eigen::Vector3d a = mesh.positions().row(mesh.faces()(f, 0));
    const Eigen::Vector3d b = mesh.positions().row(mesh.faces()(f, 1));
    const Eigen::Vector3d c = mesh.positions().row(mesh.faces()(f, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
  }
  return total;
}
} // namespace

TEST(LinearSubdivision, KeepsVerticesTopologyOrientationAndArea)
{
  for (const test::MeshData& data : { test::icosphere(2), test::grid(4) })
  {
    const SurfaceMesh mesh = test::buildMesh(data);
    SurfaceMesh refined;
    ASSERT_TRUE(linearSubdivision(mesh, refined).ok());
    EXPECT_EQ(refined.faceCount(), 4 * mesh.faceCount());
    EXPECT_EQ(refined.vertexCount(), mesh.vertexCount() + mesh.edgeCount());
    EXPECT_EQ(refined.eulerCharacteristic(), mesh.eulerCharacteristic());
    EXPECT_TRUE(refined.orientedConsistently());
    EXPECT_EQ(refined.boundaryLoops().size(), mesh.boundaryLoops().size());
    EXPECT_TRUE(refined.positions().topRows(mesh.vertexCount()) == mesh.positions());
    EXPECT_NEAR(area(refined), area(mesh), 1e-12 * area(mesh));
    // The midpoint of edge e is vertex #V + e, joined to both ends of e.
    const auto& ev = mesh.edgeVertices(0);
    EXPECT_GE(refined.findEdge(ev[0], mesh.vertexCount()), 0);
    EXPECT_GE(refined.findEdge(ev[1], mesh.vertexCount()), 0);
  }
}
