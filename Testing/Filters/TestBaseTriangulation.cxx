// Stage 2's combinatorial part (vertex splits, T, site insertion) on the bundled model and the
// shared meshes.
#include "TestUtilities.h"

#include "BaseTriangulationConstruction.h"
#include "PolyDataAdapters.h"
#include "WideCornerFlips.h"
#include "vtkBaseTriangulation.h"
#include "vtkHarmonicCellDecomposition.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

using namespace tqm::test;

namespace
{
tqm::Status construct(vtkPolyData* mesh,
  vtkPolyData* features,
  tqm::SurfaceMesh& surface,
  tqm::BaseTriangulationResult& result,
  bool autoInsert = true,
  double maxPatchAreaRatio = tqm::BaseTriangulationOptions().MaxPatchAreaRatio,
  double flipAngle = tqm::BaseTriangulationOptions().FlipAngle)
{
  tqm::FeatureInput input;
  tqm::Status st = tqm::surfaceMeshFromPolyData(mesh, surface);
  st = st ? tqm::featureInputFromPolyData(features, mesh, surface, 0.01, input) : st;
  if (!st)
  {
    return st;
  }
  tqm::BaseTriangulationOptions options;
  options.AutoInsertSites = autoInsert;
  options.MaxPatchAreaRatio = maxPatchAreaRatio;
  options.FlipAngle = flipAngle;
  return tqm::constructBaseTriangulation(surface, input, options, result);
}

double triangleArea(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  return 0.5 * (b - a).cross(c - a).norm();
}

/// What the patch layout must be: every refined face in one patch, each patch mapped one-to-one
/// into its base triangle, the patches' areas summing to the surface's, and paths meeting only at
/// base vertices.
void expectValidLayout(const tqm::SurfaceMesh& surface,
  const tqm::BaseTriangulationResult& result,
  const std::string& name)
{
  const tqm::PatchLayout& layout = result.Layout;
  const tqm::BaseTriangulation& T = result.Triangulation;
  double surfaceArea = 0.0, patchArea = 0.0;
  for (int f = 0; f < surface.faceCount(); ++f)
  {
    const auto& F = surface.faces();
    const auto& V = surface.positions();
    surfaceArea += triangleArea(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2)));
  }
  std::vector<int> patchFaceCount(T.Triangles.size(), 0);
  ASSERT_EQ(layout.FacePatch.size(), layout.Faces.size()) << name;
  for (size_t f = 0; f < layout.Faces.size(); ++f)
  {
    const auto& c = layout.Faces[f];
    patchArea +=
      triangleArea(layout.Positions[c[0]], layout.Positions[c[1]], layout.Positions[c[2]]);
    ASSERT_GE(layout.FacePatch[f], 0) << name;
    ++patchFaceCount[layout.FacePatch[f]];
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(layout.PatchVertexOrigin[layout.PatchFaces[f][k]], c[k]) << name;
    }
  }
  EXPECT_NEAR(patchArea, surfaceArea, 1e-9 * surfaceArea) << name;
  // The pieces of every input triangle tile it: each lies in one patch, none overlap.
  std::vector<double> pieceArea(result.Mesh.faceCount(), 0.0);
  for (size_t f = 0; f < layout.Faces.size(); ++f)
  {
    const auto& c = layout.Faces[f];
    pieceArea[layout.FaceOrigin[f]] +=
      triangleArea(layout.Positions[c[0]], layout.Positions[c[1]], layout.Positions[c[2]]);
  }
  for (int f = 0; f < result.Mesh.faceCount(); ++f)
  {
    const auto& F = result.Mesh.faces();
    const auto& V = result.Mesh.positions();
    const double area = triangleArea(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2)));
    ASSERT_NEAR(pieceArea[f], area, 1e-9 * area + 1e-15) << name << ": triangle " << f;
  }
  EXPECT_EQ(std::count(patchFaceCount.begin(), patchFaceCount.end(), 0), 0) << name;
  EXPECT_EQ(layout.InvertedFaceCount, 0) << name;
  EXPECT_GT(layout.SmallestRelativeArea, 0.0) << name;
  // Barycentric coordinates: in [0, 1], summing to 1.
  const auto& B = layout.PatchVertexCoordinates;
  EXPECT_NEAR((B.rowwise().sum().array() - 1.0).abs().maxCoeff(), 0.0, 1e-9) << name;
  EXPECT_GE(B.minCoeff(), -1e-9) << name;
  // Paths meet only at base vertices.
  std::map<int, int> uses;
  for (const auto& path : layout.EdgePaths)
  {
    for (size_t k = 1; k + 1 < path.size(); ++k)
    {
      EXPECT_EQ(++uses[path[k]], 1) << name << ": vertex " << path[k] << " is on two paths";
    }
  }
}

/// What T must be, whatever the input: closed (or bounded by the boundary segments) and
/// consistently oriented, with the surface's Euler characteristic, and every curve segment one edge
/// of it.
void expectValid(const tqm::SurfaceMesh& surface,
  const tqm::BaseTriangulationResult& result,
  const std::string& name)
{
  const tqm::BaseTriangulation& T = result.Triangulation;
  EXPECT_TRUE(result.Problems.empty()) << name;
  EXPECT_EQ(T.eulerCharacteristic(), surface.eulerCharacteristic()) << name;
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : T.Triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++directed[std::make_pair(t[c], t[(c + 1) % 3])];
    }
  }
  int segments = 0, curveEdges = 0;
  for (const tqm::Feature& f : result.Features.Features)
  {
    segments += f.Kind != tqm::FeatureKind::Site;
  }
  for (size_t e = 0; e < T.Edges.size(); ++e)
  {
    const int a = T.Edges[e][0], b = T.Edges[e][1];
    const int forward = directed[std::make_pair(a, b)], backward = directed[std::make_pair(b, a)];
    EXPECT_EQ(forward + backward, T.EdgeOnBoundary[e] ? 1 : 2)
      << name << ": edge (" << a << ", " << b << ")";
    EXPECT_LE(forward, 1) << name;
    EXPECT_LE(backward, 1) << name;
    curveEdges += T.EdgeFeature[e] >= 0;
  }
  EXPECT_EQ(curveEdges, segments) << name;
  // The base vertices of curve segments are the segments' ends, on the surface.
  for (int i = 0; i < result.Features.size(); ++i)
  {
    const tqm::Feature& f = result.Features.Features[i];
    if (f.Kind != tqm::FeatureKind::Site)
    {
      const int e =
        T.findEdge(result.Labeling.FeatureEnds[i][0], result.Labeling.FeatureEnds[i][1]);
      ASSERT_GE(e, 0) << name;
      EXPECT_EQ(T.EdgeFeature[e], i) << name;
      EXPECT_TRUE(T.Vertices[T.Edges[e][0]].MeshVertex == f.Vertices.front() ||
        T.Vertices[T.Edges[e][1]].MeshVertex == f.Vertices.front())
        << name;
      // Its path is the curve's, vertex by vertex (the refined surface adds one vertex, where it
      // crosses from one end's cell into the other's).
      std::vector<int> path;
      for (int v : result.Layout.EdgePaths[e])
      {
        if (v < result.Mesh.vertexCount())
        {
          path.push_back(v);
        }
      }
      if (path.front() != f.Vertices.front())
      {
        std::reverse(path.begin(), path.end());
      }
      EXPECT_EQ(path, f.Vertices) << name << ": " << result.Features.describe(i);
      EXPECT_EQ(result.Layout.EdgePaths[e].size(), f.Vertices.size() + 1) << name;
    }
  }
  expectValidLayout(surface, result, name);
}
} // namespace

TEST(BaseTriangulation, BundledModelNeedsAndGetsInsertedSites)
{
  auto mesh = readHexnut();
  tqm::SurfaceMesh surface;
  tqm::BaseTriangulationResult result;
  // The cells of the hole's cut points meet twice around the sites: no T without help ...
  tqm::Status st = construct(mesh, readHexnutFeatures(mesh), surface, result, false);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("automatic site insertion is off"), std::string::npos)
    << st.message();
  EXPECT_NE(st.message().find("meet along 2 separate interfaces"), std::string::npos)
    << st.message();
  // ... and a valid one with it.
  st = construct(mesh, readHexnutFeatures(mesh), surface, result);
  ASSERT_TRUE(st.ok()) << st.message();
  expectValid(surface, result, "hexnut");
  EXPECT_FALSE(result.InsertedSites.empty());
  for (int v : result.InsertedSites)
  {
    ASSERT_GE(result.Features.VertexFeature[v], 0);
    EXPECT_EQ(
      result.Features.Features[result.Features.VertexFeature[v]].Kind, tqm::FeatureKind::Site);
  }
}

TEST(BaseTriangulation, SharedMeshesConverge)
{
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  for (const auto& sharedCase : sharedFeatureCases())
  {
    const std::string& featureName = sharedCase.second;
    vtkSmartPointer<vtkPolyData> mesh, features;
    std::string error;
    ASSERT_TRUE(readSharedCase(sharedCase, mesh, features, error)) << error;
    tqm::SurfaceMesh surface;
    tqm::BaseTriangulationResult result;
    const tqm::Status st = construct(mesh, features, surface, result);
    ASSERT_TRUE(st.ok()) << featureName << ": " << st.message();
    expectValid(surface, result, featureName);
    // With one triangle of T per three-label face, even the dense crease sets converge on the
    // input mesh, in few rounds (those that give squeezed patches a site included).
    EXPECT_EQ(result.Refinements, 0) << featureName;
    EXPECT_LE(result.Rounds, 20) << featureName;
    std::cout << featureName << ": " << result.Rounds << " rounds, " << result.InsertedSites.size()
              << " inserted sites, T with " << result.Triangulation.Vertices.size()
              << " vertices and " << result.Triangulation.Triangles.size() << " triangles; "
              << result.Layout.Faces.size() << " faces in the patches, smallest relative area "
              << result.Layout.SmallestRelativeArea << "\n";
  }
}

TEST(BaseTriangulation, StopsInsertingWhereSitesDoNotHelp)
{
  // Fandisk's crease that ends two edges beside another, with that other cut there but no curve
  // across the gap (the join without its joining curve): two cells meet twice beside the gap, and
  // every site inserted for them leaves them so. Insertion stops after a few rounds of that, with
  // the last valid T, instead of running all 40.
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  vtkSmartPointer<vtkPolyData> mesh, features;
  std::string error;
  ASSERT_TRUE(readSharedCase({ "fandisk.off", "fandisk-sharp40" }, mesh, features, error)) << error;
  tqm::SurfaceMesh surface;
  tqm::FeatureInput input;
  ASSERT_TRUE(tqm::surfaceMeshFromPolyData(mesh, surface).ok());
  ASSERT_TRUE(tqm::featureInputFromPolyData(features, mesh, surface, 0.01, input).ok());
  ASSERT_EQ(input.Notes.size(), 1u); // the join: curve 6 cut, curves 33 and 34 appended
  ASSERT_EQ(input.Curves.size(), 35u);
  input.Curves.pop_back();
  tqm::BaseTriangulationResult result;
  const tqm::Status st =
    tqm::constructBaseTriangulation(surface, input, tqm::BaseTriangulationOptions(), result);
  ASSERT_TRUE(st.ok()) << st.message();
  expectValid(surface, result, "fandisk without the joining curve");
  EXPECT_EQ(result.Refinements, 0);
  EXPECT_LE(result.Rounds, 12);
  // The last valid T was kept without the mesh (the rounds do not change it): the result has it.
  EXPECT_EQ(result.Mesh.positions(), surface.positions());
  EXPECT_EQ(result.Mesh.faces(), surface.faces());
  EXPECT_EQ(result.Mesh.edgeCount(), surface.edgeCount());
}

/// The largest patch's area over the median patch's.
double patchAreaSpread(const tqm::BaseTriangulationResult& result)
{
  const tqm::PatchLayout& layout = result.Layout;
  std::vector<double> area(result.Triangulation.Triangles.size(), 0.0);
  for (size_t f = 0; f < layout.Faces.size(); ++f)
  {
    const auto& c = layout.Faces[f];
    area[layout.FacePatch[f]] +=
      triangleArea(layout.Positions[c[0]], layout.Positions[c[1]], layout.Positions[c[2]]);
  }
  std::vector<double> sorted = area;
  std::sort(sorted.begin(), sorted.end());
  return sorted.back() / sorted[sorted.size() / 2];
}

TEST(BaseTriangulation, LargePatchesGetSites)
{
  // Patches more than MaxPatchAreaRatio times the median get a site: the spread of patch areas
  // never grows, and shrinks where it was large.
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  int improved = 0;
  for (const auto& sharedCase : sharedFeatureCases())
  {
    vtkSmartPointer<vtkPolyData> mesh, features;
    std::string error;
    ASSERT_TRUE(readSharedCase(sharedCase, mesh, features, error)) << error;
    tqm::SurfaceMesh surface;
    tqm::BaseTriangulationResult plain, balanced;
    ASSERT_TRUE(construct(mesh, features, surface, plain, true, 0.0).ok());
    ASSERT_TRUE(construct(mesh, features, surface, balanced, true, 4.0).ok());
    expectValid(surface, balanced, sharedCase.second);
    const double before = patchAreaSpread(plain), after = patchAreaSpread(balanced);
    std::cout << sharedCase.second << ": largest patch / median " << before << " -> " << after
              << "\n";
    EXPECT_LE(after, before * (1.0 + 1e-9)) << sharedCase.second;
    improved += after < 0.75 * before;
  }
  EXPECT_GE(improved, 3);
}

/// How far the patch corners of T go beyond `limit` degrees, summed, and their number.
std::pair<double, int> wideCorners(const tqm::BaseTriangulationResult& result, double limit)
{
  const tqm::PatchLayout& layout = result.Layout;
  std::pair<double, int> excess{ 0.0, 0 };
  for (const auto& corners :
    tqm::patchCornerAngles(layout.Positions, layout.Faces, layout.FacePatch, result.Triangulation))
  {
    for (double angle : corners)
    {
      const double degrees = angle * 180.0 / M_PI;
      excess.first += std::max(0.0, degrees - limit);
      excess.second += degrees > limit;
    }
  }
  return excess;
}

TEST(BaseTriangulation, FlipsNarrowWideCornersAlongCreases)
{
  // The CAD models' slivers along straight creases: flips leave a valid T (every curve segment
  // still an edge, the layout one-to-one) with the same vertices and fewer, narrower wide corners.
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  int flipped = 0;
  for (const auto& sharedCase : sharedFeatureCases())
  {
    const std::string& name = sharedCase.second;
    if (name.find("sharp") == std::string::npos)
    {
      continue;
    }
    vtkSmartPointer<vtkPolyData> mesh, features;
    std::string error;
    ASSERT_TRUE(readSharedCase(sharedCase, mesh, features, error)) << error;
    tqm::SurfaceMesh surface;
    tqm::BaseTriangulationResult dual, flips;
    ASSERT_TRUE(construct(mesh, features, surface, dual, true, 4.0, 360.0).ok()) << name;
    ASSERT_TRUE(construct(mesh, features, surface, flips, true, 4.0, 150.0).ok()) << name;
    expectValid(surface, flips, name);
    EXPECT_TRUE(flips.FlipFailure.empty()) << name << ": " << flips.FlipFailure;
    EXPECT_EQ(dual.Layout.Flips, 0) << name;
    EXPECT_EQ(flips.InsertedSites, dual.InsertedSites) << name;
    EXPECT_EQ(flips.Triangulation.Edges.size(), dual.Triangulation.Edges.size()) << name;
    const auto before = wideCorners(dual, 150.0), after = wideCorners(flips, 150.0);
    std::cout << name << ": " << flips.Layout.Flips << " flips; corners over 150 degrees "
              << before.second << " -> " << after.second << ", by " << before.first << " -> "
              << after.first << " degrees in all\n";
    int made = 0;
    for (int t : flips.Triangulation.TriangleFace)
    {
      made += t < 0;
    }
    EXPECT_LE(made, 2 * flips.Layout.Flips) << name;
    EXPECT_GE(made, flips.Layout.Flips > 0 ? 2 : 0) << name;
    EXPECT_LE(after.second, before.second) << name;
    if (flips.Layout.Flips > 0)
    {
      EXPECT_LT(after.first, before.first) << name;
    }
    flipped += flips.Layout.Flips > 0;
  }
  EXPECT_GE(flipped, 2); // fandisk and mech-holes-shark at least
}

TEST(vtkBaseTriangulation, OutputsTWithNamedArrays)
{
  auto mesh = readHexnut();
  vtkNew<vtkBaseTriangulation> filter;
  filter->SetInputData(0, mesh);
  filter->SetFeaturesData(readHexnutFeatures(mesh));
  ASSERT_EQ(filter->GetExecutive()->Update(), 1);
  vtkPolyData* T = filter->GetOutput();
  ASSERT_GT(T->GetNumberOfPolys(), 0);
  EXPECT_EQ(T->GetNumberOfPoints() - T->GetNumberOfLines() + T->GetNumberOfPolys(), 0);
  vtkDataArray* curve = T->GetCellData()->GetArray("CurveId");
  ASSERT_NE(curve, nullptr);
  int curveEdges = 0;
  for (vtkIdType c = 0; c < T->GetNumberOfLines(); ++c)
  {
    curveEdges += curve->GetComponent(c, 0) >= 0;
  }
  EXPECT_EQ(curveEdges, 18 + 6); // 18 straight creases and the two hole circles in thirds
  for (const char* name : { "FeatureIndex", "MeshVertexId", "Inserted" })
  {
    EXPECT_NE(T->GetPointData()->GetArray(name), nullptr) << name;
  }
  // Output 1, the patch layout: every patch a separate disk, its points' coordinates barycentric.
  vtkPolyData* patches = filter->GetPatchLayout();
  ASSERT_GT(patches->GetNumberOfPolys(), 0);
  vtkDataArray* baseTriangle = patches->GetCellData()->GetArray("BaseTriangle");
  vtkDataArray* coordinates = patches->GetPointData()->GetArray("BaseCoordinates");
  vtkDataArray* original = patches->GetPointData()->GetArray("OriginalPointId");
  ASSERT_NE(baseTriangle, nullptr);
  ASSERT_NE(coordinates, nullptr);
  ASSERT_NE(original, nullptr);
  ASSERT_NE(patches->GetCellData()->GetArray("InputTriangle"), nullptr);
  EXPECT_EQ(baseTriangle->GetRange()[1], T->GetNumberOfPolys() - 1);
  EXPECT_EQ(coordinates->GetNumberOfComponents(), 3);
  EXPECT_EQ(patches->GetFieldData()->GetArray("InvertedTriangleCount")->GetComponent(0, 0), 0);
  // A base vertex's point has coordinates (1, 0, 0), (0, 1, 0) or (0, 0, 1) in every patch.
  std::map<vtkIdType, vtkIdType> baseVertexAt; // surface point -> base vertex
  for (vtkIdType b = 0; b < T->GetNumberOfPoints(); ++b)
  {
    baseVertexAt[T->GetPointData()->GetArray("MeshVertexId")->GetComponent(b, 0)] = b;
  }
  int corners = 0;
  for (vtkIdType p = 0; p < patches->GetNumberOfPoints(); ++p)
  {
    if (baseVertexAt.count(static_cast<vtkIdType>(original->GetComponent(p, 0))))
    {
      const double largest = std::max({ coordinates->GetComponent(p, 0),
        coordinates->GetComponent(p, 1),
        coordinates->GetComponent(p, 2) });
      EXPECT_NEAR(largest, 1.0, 1e-12);
      ++corners;
    }
  }
  EXPECT_EQ(corners, 3 * T->GetNumberOfPolys());
  vtkDataArray* inserted = T->GetPointData()->GetArray("Inserted");
  EXPECT_EQ(inserted->GetRange()[1], 1);
  EXPECT_EQ(T->GetFieldData()->GetArray("EulerCharacteristic")->GetComponent(0, 0), 0);
  // Points sit on their surface vertices.
  vtkDataArray* ids = T->GetPointData()->GetArray("MeshVertexId");
  for (vtkIdType b = 0; b < T->GetNumberOfPoints(); ++b)
  {
    double p[3], q[3];
    T->GetPoint(b, p);
    mesh->GetPoint(static_cast<vtkIdType>(ids->GetComponent(b, 0)), q);
    EXPECT_EQ(p[0], q[0]);
    EXPECT_EQ(p[2], q[2]);
  }
  // The user's own decomposition, reported under "Initial..." names, is stage 1's, though sites
  // were inserted since.
  vtkNew<vtkHarmonicCellDecomposition> stage1;
  stage1->SetInputData(0, mesh);
  stage1->SetInputData(1, readHexnutFeatures(mesh));
  ASSERT_EQ(stage1->GetExecutive()->Update(), 1);
  vtkFieldData* own = stage1->GetOutput()->GetFieldData();
  vtkFieldData* initial = T->GetFieldData();
  for (const std::string name : { "FeatureCount",
         "CellVertexCount",
         "CellComponentCount",
         "CellEulerCharacteristic",
         "CellIsDisk",
         "JunctionCellCount",
         "RepeatedInterfaces",
         "ClosedBallProperty" })
  {
    vtkDataArray* expected = own->GetArray(name.c_str());
    vtkDataArray* reported = initial->GetArray(("Initial" + name).c_str());
    ASSERT_NE(reported, nullptr) << name;
    ASSERT_EQ(reported->GetNumberOfTuples(), expected->GetNumberOfTuples()) << name;
    for (vtkIdType i = 0; i < expected->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < expected->GetNumberOfComponents(); ++c)
      {
        EXPECT_EQ(reported->GetComponent(i, c), expected->GetComponent(i, c)) << name << " " << i;
      }
    }
  }
  EXPECT_EQ(initial->GetArray("InitialFeatureCount")->GetComponent(0, 0), 27);
  EXPECT_GT(filter->GetInitialSolveSeconds(), 0.0);
}

TEST(vtkBaseTriangulation, FlipsEdgesAndMarksTheirTriangles)
{
  // The hex nut has no corner over 150 degrees to flip; over 120 it has two (its quads are worse
  // for them: the default is 150). T stays closed, oriented and of genus 1, with every crease.
  auto mesh = readHexnut();
  std::set<std::pair<vtkIdType, vtkIdType>> unflippedCurves;
  for (const double angle : { 150.0, 120.0 })
  {
    vtkNew<vtkBaseTriangulation> filter;
    filter->SetInputData(0, mesh);
    filter->SetFeaturesData(readHexnutFeatures(mesh));
    filter->SetFlipAngle(angle);
    ASSERT_EQ(filter->GetExecutive()->Update(), 1);
    const int expected = angle < 150.0 ? 2 : 0;
    EXPECT_EQ(filter->GetFlips(), expected) << angle;
    vtkPolyData* T = filter->GetOutput();
    EXPECT_EQ(T->GetFieldData()->GetArray("FlipCount")->GetComponent(0, 0), expected) << angle;
    vtkDataArray* flipped = T->GetCellData()->GetArray("Flipped");
    vtkDataArray* curve = T->GetCellData()->GetArray("CurveId");
    ASSERT_NE(flipped, nullptr);
    int marked = 0, curveEdges = 0;
    for (vtkIdType c = 0; c < T->GetNumberOfCells(); ++c)
    {
      marked += flipped->GetComponent(c, 0) != 0;
      EXPECT_TRUE(T->GetCellType(c) == VTK_TRIANGLE || flipped->GetComponent(c, 0) == 0);
      curveEdges += T->GetCellType(c) == VTK_LINE && curve->GetComponent(c, 0) >= 0;
    }
    EXPECT_GE(marked, expected > 0 ? 3 : 0) << angle; // two flips share no more than a triangle
    EXPECT_LE(marked, 2 * expected) << angle;
    EXPECT_EQ(curveEdges, 18 + 6) << angle;
    std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
    for (vtkIdType c = T->GetNumberOfLines(); c < T->GetNumberOfCells(); ++c)
    {
      vtkIdType n = 0;
      const vtkIdType* ids = nullptr;
      T->GetCellPoints(c, n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        ++directed[{ ids[k], ids[(k + 1) % n] }];
      }
    }
    for (const auto& [edge, count] : directed)
    {
      EXPECT_EQ(count, 1) << angle;
      EXPECT_EQ(directed.count({ edge.second, edge.first }), 1u) << angle;
    }
    EXPECT_EQ(T->GetNumberOfPoints() - T->GetNumberOfLines() + T->GetNumberOfPolys(), 0) << angle;
    EXPECT_EQ(static_cast<vtkIdType>(directed.size()), 2 * T->GetNumberOfLines()) << angle;
    // The lines are the triangles' edges, the curves among them those without flips.
    std::set<std::pair<vtkIdType, vtkIdType>> lines, curves;
    for (vtkIdType c = 0; c < T->GetNumberOfLines(); ++c)
    {
      const vtkIdType a = T->GetCell(c)->GetPointId(0), b = T->GetCell(c)->GetPointId(1);
      lines.insert({ std::min(a, b), std::max(a, b) });
      if (curve->GetComponent(c, 0) >= 0)
      {
        curves.insert({ std::min(a, b), std::max(a, b) });
      }
      EXPECT_EQ(directed.count({ a, b }), 1u) << angle << ": line " << c;
    }
    EXPECT_EQ(lines.size(), static_cast<size_t>(T->GetNumberOfLines())) << angle;
    if (unflippedCurves.empty())
    {
      unflippedCurves = curves;
    }
    EXPECT_EQ(curves, unflippedCurves) << angle;
    EXPECT_EQ(filter->GetPatchLayout()
                ->GetFieldData()
                ->GetArray("InvertedTriangleCount")
                ->GetComponent(0, 0),
      0)
      << angle;
  }
}

TEST(BaseTriangulation, LayoutNeedsTheDualOfTheCells)
{
  // Once T has flipped edges, it is no longer what the layout is read from: refused, not a
  // failure deep inside.
  auto mesh = readHexnut();
  tqm::SurfaceMesh surface;
  tqm::BaseTriangulationResult result;
  ASSERT_TRUE(construct(mesh, readHexnutFeatures(mesh), surface, result, true, 4.0, 120.0).ok());
  ASSERT_GT(result.Layout.Flips, 0);
  tqm::PatchLayout layout;
  const tqm::Status st = tqm::buildPatchLayout(
    result.Mesh, result.Features, result.Labeling, result.Triangulation, layout);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("made by an edge flip"), std::string::npos) << st.message();
}

TEST(vtkBaseTriangulation, ReportsWhyWithoutInsertion)
{
  auto mesh = readHexnut();
  vtkNew<vtkBaseTriangulation> filter;
  filter->SetInputData(0, mesh);
  filter->SetFeaturesData(readHexnutFeatures(mesh));
  ASSERT_EQ(filter->GetExecutive()->Update(), 1);
  ASSERT_GT(filter->GetPatchLayout()->GetNumberOfPoints(), 0);
  // The same features without insertion fail, and neither output keeps the earlier result.
  filter->AutoInsertSitesOff();
  vtkNew<ErrorCatcher> errors;
  errors->watch(filter);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetPatchLayout()->GetNumberOfPoints(), 0);
  EXPECT_NE(errors->Messages.find("the cells of base vertices"), std::string::npos)
    << errors->Messages;
  std::ostringstream os;
  filter->Print(os);
  for (const char* name : { "AutoInsertSites: Off",
         "MaxRounds: 40",
         "MaxRefinements: 2",
         "SnapTolerance: 0.01",
         "ClampNegativeWeights: On" })
  {
    EXPECT_NE(os.str().find(name), std::string::npos) << name;
  }
}

TEST(vtkBaseTriangulation, NeedsAConsistentlyOrientedSurface)
{
  auto mesh = readHexnut();
  vtkNew<vtkPolyData> flipped;
  flipped->DeepCopy(mesh);
  flipped->ReverseCell(0);
  vtkNew<vtkBaseTriangulation> filter;
  filter->SetInputData(0, flipped);
  filter->SetFeaturesData(readHexnutFeatures(mesh));
  vtkNew<ErrorCatcher> errors;
  errors->watch(filter);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("not consistently oriented: triangles 0 and "), std::string::npos)
    << errors->Messages;
}
