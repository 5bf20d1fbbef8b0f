#include "BaseTriangulation.h"
#include "HarmonicCellDecomposition.h"
#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <map>

using namespace tqm;

namespace
{
/// Stage 1, the vertex splits and T, without site insertion.
void triangulate(const SurfaceMesh& mesh,
  const FeatureInput& input,
  FeatureSet& features,
  BaseTriangulation& T,
  std::vector<BaseTriangulationProblem>& problems)
{
  ASSERT_TRUE(buildFeatureSet(mesh, input, features).ok());
  HarmonicCellDecompositionResult harmonic;
  ASSERT_TRUE(
    harmonicCellDecomposition(mesh, features, HarmonicCellDecompositionOptions(), harmonic).ok());
  BaseVertexLabeling labeling;
  baseVertexLabeling(mesh, features, harmonic.Label, labeling);
  extractBaseTriangulation(mesh, features, labeling, T, problems);
}

/// Every edge used once in each direction.
void expectClosedAndOriented(const BaseTriangulation& T)
{
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : T.Triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++directed[{ t[c], t[(c + 1) % 3] }];
    }
  }
  for (const auto& [edge, count] : directed)
  {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({ edge.second, edge.first }), 1u);
  }
}

std::string describe(const std::vector<BaseTriangulationProblem>& problems)
{
  std::string text;
  for (const auto& p : problems)
  {
    text += p.Description + "\n";
  }
  return text;
}

} // namespace

TEST(BaseTriangulation, OctahedralSitesGiveAnOctahedron)
{
  const test::MeshData sphere = test::icosphere(4);
  const SurfaceMesh mesh = test::buildMesh(sphere);
  FeatureInput input;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double sign : { 1.0, -1.0 })
    {
      Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
      p(axis) = sign;
      input.Sites.push_back(test::nearestVertex(sphere.V, p));
    }
  }
  FeatureSet features;
  BaseTriangulation T;
  std::vector<BaseTriangulationProblem> problems;
  triangulate(mesh, input, features, T, problems);
  ASSERT_TRUE(problems.empty()) << describe(problems);
  EXPECT_EQ(T.Vertices.size(), 6u);
  EXPECT_EQ(T.Edges.size(), 12u);
  EXPECT_EQ(T.Triangles.size(), 8u);
  expectClosedAndOriented(T);
  // Outward like the sphere: the triangle normals point away from the centre.
  for (const auto& t : T.Triangles)
  {
    const Eigen::Vector3d a = sphere.V.row(T.Vertices[t[0]].MeshVertex);
    const Eigen::Vector3d b = sphere.V.row(T.Vertices[t[1]].MeshVertex);
    const Eigen::Vector3d c = sphere.V.row(T.Vertices[t[2]].MeshVertex);
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0.0);
  }
}

TEST(BaseTriangulation, CubeEdgesAsCurvesAreEdgesOfT)
{
  const test::MeshData box = test::cube(12);
  const SurfaceMesh mesh = test::buildMesh(box);
  FeatureInput input;
  auto corner = [&](int x, int y, int z)
  { return test::nearestVertex(box.V, Eigen::RowVector3d(x, y, z)); };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int s : { -1, 1 })
    {
      for (int t : { -1, 1 })
      {
        int a[3], b[3];
        a[axis] = -1;
        b[axis] = 1;
        a[(axis + 1) % 3] = b[(axis + 1) % 3] = s;
        a[(axis + 2) % 3] = b[(axis + 2) % 3] = t;
        input.Curves.push_back({ corner(a[0], a[1], a[2]), corner(b[0], b[1], b[2]) });
      }
    }
  }
  FeatureSet features;
  BaseTriangulation T;
  std::vector<BaseTriangulationProblem> problems;
  triangulate(mesh, input, features, T, problems);
  ASSERT_TRUE(problems.empty()) << describe(problems);
  // 8 corners; each square face is a 4-cell junction split into 2 triangles.
  EXPECT_EQ(T.Vertices.size(), 8u);
  EXPECT_EQ(T.Triangles.size(), 12u);
  EXPECT_EQ(T.Edges.size(), 18u);
  expectClosedAndOriented(T);
  int curveEdges = 0;
  for (size_t e = 0; e < T.Edges.size(); ++e)
  {
    curveEdges += T.EdgeFeature[e] >= 0;
  }
  EXPECT_EQ(curveEdges, 12);
}
