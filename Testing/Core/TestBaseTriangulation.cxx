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

/// The surface of [-1, 1]^3 with n x n squares per face, each split into two triangles, outward.
test::MeshData cube(int n)
{
  std::map<std::array<int, 3>, int> index; // integer lattice point -> vertex
  std::vector<Eigen::RowVector3d> points;
  std::vector<std::array<int, 3>> faces;
  auto vertex = [&](const std::array<int, 3>& q)
  {
    const auto [it, inserted] = index.emplace(q, static_cast<int>(points.size()));
    if (inserted)
    {
      points.emplace_back(2.0 * q[0] / n - 1, 2.0 * q[1] / n - 1, 2.0 * q[2] / n - 1);
    }
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side : { 0, n })
    {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          std::array<int, 3> q[4];
          for (int k = 0; k < 4; ++k)
          {
            q[k][axis] = side;
            q[k][u] = i + (k == 1 || k == 2);
            q[k][w] = j + (k >= 2);
          }
          const int a = vertex(q[0]), b = vertex(q[1]), c = vertex(q[2]), d = vertex(q[3]);
          if (side == n)
          {
            faces.push_back({ a, b, c });
            faces.push_back({ a, c, d });
          }
          else
          {
            faces.push_back({ a, c, b });
            faces.push_back({ a, d, c });
          }
        }
      }
    }
  }
  test::MeshData m;
  m.V.resize(static_cast<int>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i)
  {
    m.V.row(static_cast<int>(i)) = points[i];
  }
  m.F.resize(static_cast<int>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    m.F.row(static_cast<int>(f)) << faces[f][0], faces[f][1], faces[f][2];
  }
  return m;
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
  const test::MeshData box = cube(12);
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
