#include "BaseTriangulation.h"
#include "BaseTriangulationConstruction.h"
#include "HarmonicCellDecomposition.h"
#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <atomic>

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
  const FeatureInput input = test::octahedralSites(sphere.V);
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
  const FeatureInput input = test::cubeEdgeCurves(box);
  FeatureSet features;
  BaseTriangulation T;
  std::vector<BaseTriangulationProblem> problems;
  triangulate(mesh, input, features, T, problems);
  ASSERT_TRUE(problems.empty()) << describe(problems);
  // 8 corners; the four corner cells of each square meet at two points (two faces with three
  // labels), so each square gives 2 triangles.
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

namespace
{
/// Stage 2 without site insertion, with the patch layout, which must be one-to-one.
void layOut(const SurfaceMesh& mesh, const FeatureInput& input, BaseTriangulationResult& result)
{
  BaseTriangulationOptions options;
  options.AutoInsertSites = false;
  const Status st = constructBaseTriangulation(mesh, input, options, result);
  ASSERT_TRUE(st.ok()) << st.message();
  EXPECT_EQ(result.Layout.InvertedFaceCount, 0);
}

double area(const std::vector<Eigen::Vector3d>& P, const std::array<int, 3>& f)
{
  return 0.5 * (P[f[1]] - P[f[0]]).cross(P[f[2]] - P[f[0]]).norm();
}
} // namespace

TEST(PatchLayout, GivesTheSameMapsOnAnyExecutor)
{
  // The patches' maps are independent: run by three threads taking them backwards, the layout is
  // the serial one bit for bit. 26 sites (towards the cube's corners, edges and faces) give T 48
  // triangles, enough for the maps to be split into ranges.
  const test::MeshData sphere = test::icosphere(4);
  const SurfaceMesh mesh = test::buildMesh(sphere);
  FeatureInput input;
  for (int x = -1; x <= 1; ++x)
  {
    for (int y = -1; y <= 1; ++y)
    {
      for (int z = -1; z <= 1; ++z)
      {
        if (x != 0 || y != 0 || z != 0)
        {
          input.Sites.push_back(
            test::nearestVertex(sphere.V, Eigen::RowVector3d(x, y, z).normalized()));
        }
      }
    }
  }
  std::atomic<int> ranges{ 0 };
  BaseTriangulationResult serial, threaded;
  ASSERT_NO_FATAL_FAILURE(layOut(mesh, input, serial));
  BaseTriangulationOptions options;
  options.AutoInsertSites = false;
  options.Parallel = test::threeThreadsBackwards(ranges);
  ASSERT_TRUE(constructBaseTriangulation(mesh, input, options, threaded).ok());
  EXPECT_GT(ranges.load(), 0);
  EXPECT_EQ(serial.Layout.PatchVertexOrigin, threaded.Layout.PatchVertexOrigin);
  EXPECT_EQ(serial.Layout.PatchFaces, threaded.Layout.PatchFaces);
  EXPECT_TRUE(serial.Layout.PatchVertexCoordinates == threaded.Layout.PatchVertexCoordinates);
}

TEST(PatchLayout, OctahedralSitesCutTheSphereIntoEightPatches)
{
  const test::MeshData sphere = test::icosphere(4);
  const SurfaceMesh mesh = test::buildMesh(sphere);
  const FeatureInput input = test::octahedralSites(sphere.V);
  BaseTriangulationResult result;
  ASSERT_NO_FATAL_FAILURE(layOut(mesh, input, result));
  const PatchLayout& layout = result.Layout;
  std::vector<double> patchArea(8, 0.0);
  double total = 0.0;
  for (size_t f = 0; f < layout.Faces.size(); ++f)
  {
    patchArea[layout.FacePatch[f]] += area(layout.Positions, layout.Faces[f]);
  }
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    const auto& F = mesh.faces();
    total += 0.5 *
      (mesh.positions().row(F(f, 1)) - mesh.positions().row(F(f, 0)))
        .cross(mesh.positions().row(F(f, 2)) - mesh.positions().row(F(f, 0)))
        .norm();
  }
  // Nearly symmetric sites: every patch is close to an eighth of the sphere.
  for (double a : patchArea)
  {
    EXPECT_NEAR(a, total / 8.0, 0.1 * total / 8.0);
  }
  // A base vertex is a corner (coordinate 1) of each of its four patches.
  for (const BaseVertex& b : result.Triangulation.Vertices)
  {
    int corners = 0;
    for (size_t p = 0; p < layout.PatchVertexOrigin.size(); ++p)
    {
      if (layout.PatchVertexOrigin[p] == b.MeshVertex)
      {
        EXPECT_NEAR(layout.PatchVertexCoordinates.row(p).maxCoeff(), 1.0, 1e-12);
        ++corners;
      }
    }
    EXPECT_EQ(corners, 4);
  }
}

TEST(PatchLayout, CubeEdgesBoundPatchesThatTileTheSquares)
{
  const test::MeshData box = test::cube(8);
  const SurfaceMesh mesh = test::buildMesh(box);
  const FeatureInput input = test::cubeEdgeCurves(box);
  BaseTriangulationResult result;
  ASSERT_NO_FATAL_FAILURE(layOut(mesh, input, result));
  const PatchLayout& layout = result.Layout;
  // The sharp edges are paths, so every patch lies in one square, and the two patches of a square
  // cover exactly its area, 4.
  std::map<int, int> squareOfPatch;
  std::map<int, double> squareArea;
  for (size_t f = 0; f < layout.Faces.size(); ++f)
  {
    const auto& c = layout.Faces[f];
    const Eigen::Vector3d n = (layout.Positions[c[1]] - layout.Positions[c[0]])
                                .cross(layout.Positions[c[2]] - layout.Positions[c[0]]);
    int axis;
    n.cwiseAbs().maxCoeff(&axis);
    const int square = 2 * axis + (n(axis) > 0);
    const auto [it, inserted] = squareOfPatch.emplace(layout.FacePatch[f], square);
    EXPECT_EQ(it->second, square) << "patch " << layout.FacePatch[f] << " folds over an edge";
    squareArea[square] += area(layout.Positions, c);
  }
  ASSERT_EQ(squareArea.size(), 6u);
  for (const auto& [square, a] : squareArea)
  {
    EXPECT_NEAR(a, 4.0, 1e-12) << "square " << square;
  }
  EXPECT_EQ(squareOfPatch.size(), 12u);
}
