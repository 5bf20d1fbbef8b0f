// Stage 3 through the pipeline: vtkBaseTriangulation's two outputs into vtkQuadTemplateArrangement,
// on the bundled model and the shared meshes.
#include "TestUtilities.h"

#include "FeatureSet.h"
#include "PolyDataAdapters.h"
#include "SurfaceMesh.h"
#include "vtkBaseTriangulation.h"
#include "vtkQuadMeshQuality.h"
#include "vtkQuadMeshSmoothing.h"
#include "vtkQuadTemplateArrangement.h"
#include "vtkTemplateQuadRemesher.h"

#include <vtkCallbackCommand.h>
#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStripper.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

using namespace tqm::test;

namespace
{
struct QuadStats
{
  int Extraordinary = 0;
  int FoldedCorners = 0; ///< corners turning against their quad's normal (scaled Jacobian <= 0)
  double MeanAngleDeviation = 0.0; ///< degrees from 90, over all quad corners
};

/// All quads, edge-manifold, consistently oriented, closed where the surface is, with the surface's
/// Euler characteristic; sum over interior points of 4 - valence is 4 chi on closed surfaces.
QuadStats expectValidQuadMesh(vtkPolyData* q, int euler, bool closed, const std::string& name)
{
  QuadStats stats;
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  std::vector<int> valence(q->GetNumberOfPoints(), 0);
  vtkIdType npts;
  const vtkIdType* pts;
  double deviation = 0.0;
  for (vtkIdType c = 0; c < q->GetNumberOfCells(); ++c)
  {
    q->GetCellPoints(c, npts, pts);
    EXPECT_EQ(npts, 4) << name << ": cell " << c;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (int k = 0; k < npts; ++k)
    {
      const Eigen::Vector3d a(q->GetPoint(pts[k])), b(q->GetPoint(pts[(k + 1) % npts]));
      const Eigen::Vector3d d(q->GetPoint(pts[(k + npts - 1) % npts]));
      normal += (b - a).cross(d - a);
    }
    for (int k = 0; k < npts; ++k)
    {
      const Eigen::Vector3d a(q->GetPoint(pts[k])), b(q->GetPoint(pts[(k + 1) % npts]));
      const Eigen::Vector3d d(q->GetPoint(pts[(k + npts - 1) % npts]));
      stats.FoldedCorners += (b - a).cross(d - a).dot(normal) <= 0.0;
    }
    for (int k = 0; k < npts; ++k)
    {
      EXPECT_EQ(++directed[std::make_pair(pts[k], pts[(k + 1) % npts])], 1) << name;
      ++valence[pts[k]];
      double a[3], b[3], d[3], u[3], v[3];
      q->GetPoint(pts[k], a);
      q->GetPoint(pts[(k + 1) % npts], b);
      q->GetPoint(pts[(k + npts - 1) % npts], d);
      vtkMath::Subtract(b, a, u);
      vtkMath::Subtract(d, a, v);
      deviation += std::abs(90.0 - vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(u, v)));
    }
  }
  stats.MeanAngleDeviation = deviation / (4.0 * q->GetNumberOfCells());
  std::set<vtkIdType> boundary;
  for (const auto& [edge, count] : directed)
  {
    if (!directed.count({ edge.second, edge.first }))
    {
      boundary.insert(edge.first);
      boundary.insert(edge.second);
    }
  }
  EXPECT_EQ(boundary.empty(), closed) << name;
  const int E = static_cast<int>((directed.size() + (closed ? 0 : boundary.size())) / 2);
  EXPECT_EQ(q->GetNumberOfPoints() - E + q->GetNumberOfCells(), euler) << name;
  int defect = 0;
  for (vtkIdType v = 0; v < q->GetNumberOfPoints(); ++v)
  {
    EXPECT_GT(valence[v], 0) << name << ": unused point " << v;
    if (!boundary.count(v))
    {
      defect += 4 - valence[v];
      stats.Extraordinary += valence[v] != 4;
    }
  }
  if (closed)
  {
    EXPECT_EQ(defect, 4 * euler) << name;
  }
  EXPECT_EQ(stats.Extraordinary,
    q->GetFieldData()->GetArray("ExtraordinaryVertexCount")->GetComponent(0, 0))
    << name;
  return stats;
}

/// Every curve segment is a chain of `n` quad edges (any number for n = 0; at most n with
/// `atMost`, as short edges of T get fewer) from one end to the other, its points on the curve's
/// path (within 1e-9 of the bounding-box diagonal).
void expectCurvesReproduced(vtkPolyData* q,
  vtkPolyData* mesh,
  vtkPolyData* features,
  int n,
  const std::string& name,
  bool atMost = false)
{
  tqm::SurfaceMesh surface;
  tqm::FeatureInput input;
  ASSERT_TRUE(tqm::surfaceMeshFromPolyData(mesh, surface).ok());
  ASSERT_TRUE(tqm::featureInputFromPolyData(features, mesh, surface, 0.01, input).ok());
  tqm::FeatureSet set;
  ASSERT_TRUE(tqm::buildFeatureSet(surface, input, set).ok());
  const double tolerance = 1e-9 * surface.boundingBoxDiagonal();
  vtkDataArray* curve = q->GetPointData()->GetArray("FeatureCurve");
  ASSERT_NE(curve, nullptr);
  std::map<int, std::vector<vtkIdType>> onCurve;
  for (vtkIdType v = 0; v < q->GetNumberOfPoints(); ++v)
  {
    const int c = static_cast<int>(curve->GetComponent(v, 0));
    if (c >= 0 || c == -2)
    {
      onCurve[c].push_back(v);
    }
  }
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < q->GetNumberOfCells(); ++c)
  {
    q->GetCellPoints(c, npts, pts);
    for (int k = 0; k < npts; ++k)
    {
      edges.insert(std::minmax(pts[k], pts[(k + 1) % npts]));
    }
  }
  int boundarySegments = 0;
  for (int i = 0; i < set.size(); ++i)
  {
    const tqm::Feature& f = set.Features[i];
    boundarySegments += f.Kind == tqm::FeatureKind::Boundary;
    if (f.Kind != tqm::FeatureKind::Curve)
    {
      continue; // boundary segments: counted below
    }
    if (n > 0 && atMost)
    {
      ASSERT_LE(onCurve[i].size(), static_cast<size_t>(n - 1)) << name << ": " << set.describe(i);
    }
    else if (n > 0)
    {
      ASSERT_EQ(onCurve[i].size(), static_cast<size_t>(n - 1)) << name << ": " << set.describe(i);
    }
    const auto distanceToPath = [&](const Eigen::Vector3d& p)
    {
      double best = 1e300;
      for (size_t k = 0; k + 1 < f.Vertices.size(); ++k)
      {
        const Eigen::Vector3d a = surface.positions().row(f.Vertices[k]);
        const Eigen::Vector3d b = surface.positions().row(f.Vertices[k + 1]);
        const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (a + s * (b - a) - p).norm());
      }
      return best;
    };
    // The chain: from the point at the curve's first end, each next point one quad edge away.
    std::set<vtkIdType> rest(onCurve[i].begin(), onCurve[i].end());
    vtkIdType at = -1;
    const Eigen::Vector3d first = surface.positions().row(f.Vertices.front());
    for (vtkIdType v = 0; v < q->GetNumberOfPoints() && at < 0; ++v)
    {
      if ((Eigen::Vector3d(q->GetPoint(v)) - first).norm() < tolerance)
      {
        at = v;
      }
    }
    ASSERT_GE(at, 0) << name << ": no quad point at the start of " << set.describe(i);
    for (size_t step = 0; step < onCurve[i].size(); ++step)
    {
      vtkIdType next = -1;
      for (vtkIdType v : rest)
      {
        if (edges.count(std::minmax(at, v)))
        {
          next = v;
        }
      }
      ASSERT_GE(next, 0) << name << ": " << set.describe(i) << " is not a chain of quad edges";
      EXPECT_LT(distanceToPath(Eigen::Vector3d(q->GetPoint(next))), tolerance) << name;
      rest.erase(next);
      at = next;
    }
    const Eigen::Vector3d last = surface.positions().row(f.Vertices.back());
    bool reachesEnd = false;
    for (vtkIdType v = 0; v < q->GetNumberOfPoints(); ++v)
    {
      reachesEnd = reachesEnd ||
        ((Eigen::Vector3d(q->GetPoint(v)) - last).norm() < tolerance &&
          edges.count(std::minmax(at, v)));
    }
    EXPECT_TRUE(reachesEnd) << name << ": " << set.describe(i) << " does not end at its end";
  }
  // The boundary: n quad edges per boundary segment (at most n), their inner points marked -2.
  if (n > 0 && atMost)
  {
    EXPECT_LE(onCurve[-2].size(), static_cast<size_t>((n - 1) * boundarySegments)) << name;
  }
  else if (n > 0)
  {
    EXPECT_EQ(onCurve[-2].size(), static_cast<size_t>((n - 1) * boundarySegments)) << name;
  }
}

/// vtkQuadMeshQuality's field data for quad mesh q of `mesh` and its features; null, with a
/// failure, when the filter fails.
vtkSmartPointer<vtkFieldData> qualityFieldData(vtkPolyData* q,
  vtkPolyData* mesh,
  vtkPolyData* features,
  const std::string& name)
{
  vtkNew<vtkQuadMeshQuality> quality;
  quality->SetInputData(0, q);
  quality->SetSurfaceData(mesh);
  quality->SetFeaturesData(features);
  if (quality->GetExecutive()->Update() != 1)
  {
    ADD_FAILURE() << name << ": the quality filter failed";
    return nullptr;
  }
  return quality->GetOutput()->GetFieldData();
}

/// The quads of q whose longest side is more than `ratio` times their shortest (strips).
int quadsLongerThan(vtkPolyData* q, double ratio)
{
  int count = 0;
  for (vtkIdType c = 0; c < q->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = q->GetCell(c);
    double shortest = VTK_DOUBLE_MAX, longest = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      double a[3], b[3];
      q->GetPoint(cell->GetPointId(k), a);
      q->GetPoint(cell->GetPointId((k + 1) % 4), b);
      const double length = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      shortest = std::min(shortest, length);
      longest = std::max(longest, length);
    }
    count += longest > ratio * shortest;
  }
  return count;
}

/// The shared camelhead and its twelve sites; false when ../shared/data is not here.
bool readCamelhead(vtkSmartPointer<vtkPolyData>& mesh, vtkSmartPointer<vtkPolyData>& features)
{
  std::string error;
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    return false;
  }
  const bool read = readSharedCase({ "camelhead.off", "camelhead-sites12" }, mesh, features, error);
  EXPECT_TRUE(read) << error;
  return read;
}
} // namespace

TEST(vtkQuadTemplateArrangement, BundledModelGivesAClosedQuadMeshAlongItsCreases)
{
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  auto q = templateQuadMesh(mesh, features, 4);
  ASSERT_GT(q->GetNumberOfCells(), 0);
  expectValidQuadMesh(q, 0, true, "hexnut");
  expectCurvesReproduced(q, mesh, features, 4, "hexnut");
  for (const char* name : { "BaseTriangle", "TemplateType", "TemplatePatch" })
  {
    EXPECT_NE(q->GetCellData()->GetArray(name), nullptr) << name;
  }
  EXPECT_NE(q->GetPointData()->GetArray("BaseVertex"), nullptr);
}

TEST(vtkQuadTemplateArrangement, AdaptiveResolutionFollowsTheEdgesAndTheCreases)
{
  // Segments by edge length: still a closed, conforming quad mesh along every crease, even from an
  // odd Resolution (the counts around unpaired triangles are made even), with a different count
  // on some crease than on another.
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  for (const int n : { 4, 5 })
  {
    auto q = templateQuadMesh(mesh, features, n, -1, true, true);
    ASSERT_GT(q->GetNumberOfCells(), 0) << n;
    expectValidQuadMesh(q, 0, true, "hexnut, adaptive");
    expectCurvesReproduced(q, mesh, features, 0, "hexnut, adaptive");
    std::map<int, int> pointsOnCurve;
    vtkDataArray* curve = q->GetPointData()->GetArray("FeatureCurve");
    for (vtkIdType v = 0; v < q->GetNumberOfPoints(); ++v)
    {
      ++pointsOnCurve[static_cast<int>(curve->GetComponent(v, 0))];
    }
    pointsOnCurve.erase(-1);
    const auto [fewest, most] = std::minmax_element(pointsOnCurve.begin(),
      pointsOnCurve.end(),
      [](const auto& x, const auto& y) { return x.second < y.second; });
    EXPECT_LT(fewest->second, most->second) << n;
  }
}

TEST(vtkTemplateQuadRemesher, AdaptiveResolutionRemeshesTheBundledModelWithoutFolds)
{
  // The hex nut's T has long creases and short ones: counts by length give every crease its own
  // number of quad edges, and nothing folds. (Before stage 4 pulled quads toward rectangles they
  // were clearly squarer, 12.1 against 13.7 degrees; at rectangle weight 0.85 7.4 against 7.8; at
  // 0.95 the rectangles take out all of the uniform counts' stretch and more, 7.2 against 6.1.)
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  std::map<bool, QuadStats> stats;
  for (const bool adaptive : { false, true })
  {
    vtkNew<vtkTemplateQuadRemesher> remesher;
    remesher->SetInputData(0, mesh);
    remesher->SetFeaturesData(features);
    remesher->SetAdaptiveResolution(adaptive);
    ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
    stats[adaptive] = expectValidQuadMesh(remesher->GetOutput(), 0, true, "hexnut");
    expectCurvesReproduced(remesher->GetOutput(), mesh, features, 0, "hexnut");
    EXPECT_EQ(stats[adaptive].FoldedCorners, 0) << adaptive;
  }
  std::cout << "hexnut mean corner deviation: uniform " << stats[false].MeanAngleDeviation
            << ", adaptive " << stats[true].MeanAngleDeviation << " degrees\n";
}

TEST(vtkQuadTemplateArrangement, SingularTemplatesNeedAnEvenResolution)
{
  auto mesh = readHexnut();
  vtkNew<vtkBaseTriangulation> base;
  base->SetInputData(0, mesh);
  base->SetFeaturesData(readHexnutFeatures(mesh));
  vtkNew<vtkQuadTemplateArrangement> quads;
  quads->SetInputConnection(0, base->GetOutputPort(0));
  quads->SetPatchLayoutConnection(base->GetOutputPort(1));
  quads->SetResolution(3);
  vtkNew<ErrorCatcher> errors;
  errors->watch(quads);
  ASSERT_EQ(quads->GetExecutive()->Update(), 0);
  EXPECT_EQ(quads->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_NE(errors->Messages.find("needs an even resolution, not 3"), std::string::npos)
    << errors->Messages;
  std::ostringstream os;
  quads->Print(os);
  for (const char* name : { "MatchingMode: MaximumWeightOfMaximumCardinality",
         "Resolution: 3",
         "AdaptiveResolution: Off",
         "ShortEdgeRatio: 0.15",
         "Mu: 0.8",
         "Lambda: 10",
         "ConvexPairsOnly: On",
         "RemoveDoublets: On" })
  {
    EXPECT_NE(os.str().find(name), std::string::npos) << name;
  }
}

TEST(vtkQuadTemplateArrangement, NeedsBothOutputsOfStageTwo)
{
  vtkNew<vtkQuadTemplateArrangement> quads;
  vtkNew<vtkPolyData> empty;
  quads->SetInputData(0, empty);
  quads->SetPatchLayoutData(empty);
  vtkNew<ErrorCatcher> errors;
  errors->watch(quads);
  EXPECT_EQ(quads->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("both inputs are needed"), std::string::npos) << errors->Messages;
}

namespace
{
/// A copy of `data` whose `attributes` array `name` lost its last value, as a hand-built input
/// might have it.
vtkSmartPointer<vtkPolyData> withShortArray(vtkPolyData* data, bool pointData, const char* name)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(data);
  vtkDataSetAttributes* attributes = pointData
    ? static_cast<vtkDataSetAttributes*>(copy->GetPointData())
    : static_cast<vtkDataSetAttributes*>(copy->GetCellData());
  vtkDataArray* array = attributes->GetArray(name);
  array->SetNumberOfTuples(array->GetNumberOfTuples() - 1);
  return copy;
}

/// Runs `filter`, expecting it to fail with `fragment` in its message and an empty output.
void expectFailureNaming(vtkPolyDataAlgorithm* filter, const std::string& fragment)
{
  vtkNew<ErrorCatcher> errors;
  errors->watch(filter);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0) << fragment;
  EXPECT_NE(errors->Messages.find(fragment), std::string::npos) << errors->Messages;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << fragment;
}
} // namespace

TEST(vtkQuadTemplateArrangement, StagesNameArraysOfTheWrongLength)
{
  // Arrays are read by element id: one a value short is refused by name, not read past its end.
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  vtkNew<vtkBaseTriangulation> base;
  base->SetInputData(0, mesh);
  base->SetFeaturesData(features);
  ASSERT_EQ(base->GetExecutive()->Update(), 1);
  const vtkIdType edgesAndTriangles = base->GetOutput()->GetNumberOfCells();
  const vtkIdType layoutPoints = base->GetPatchLayout()->GetNumberOfPoints();
  const vtkIdType layoutTriangles = base->GetPatchLayout()->GetNumberOfCells();
  const auto arrangementOf = [&](vtkPolyData* T, vtkPolyData* layout)
  {
    auto quads = vtkSmartPointer<vtkQuadTemplateArrangement>::New();
    quads->SetInputData(0, T);
    quads->SetPatchLayoutData(layout);
    return quads;
  };
  const std::string cells = std::to_string(edgesAndTriangles - 1) + " values for " +
    std::to_string(edgesAndTriangles) + " cells";
  expectFailureNaming(
    arrangementOf(withShortArray(base->GetOutput(), false, "CurveId"), base->GetPatchLayout()),
    "input 0's cell data CurveId has " + cells);
  expectFailureNaming(arrangementOf(base->GetOutput(),
                        withShortArray(base->GetPatchLayout(), true, "BaseCoordinates")),
    "input 1's point data BaseCoordinates has " + std::to_string(layoutPoints - 1) +
      " values for " + std::to_string(layoutPoints) + " points");
  expectFailureNaming(
    arrangementOf(base->GetOutput(), withShortArray(base->GetPatchLayout(), false, "BaseTriangle")),
    "input 1's cell data BaseTriangle has " + std::to_string(layoutTriangles - 1) + " values for " +
      std::to_string(layoutTriangles) + " cells");

  // The features' own ids, and a cell of theirs naming a point they do not have.
  const vtkIdType featurePoints = features->GetNumberOfPoints();
  vtkNew<vtkBaseTriangulation> shortIds;
  shortIds->SetInputData(0, mesh);
  shortIds->SetFeaturesData(withShortArray(features, true, "MeshVertexId"));
  expectFailureNaming(shortIds,
    "the features' point data MeshVertexId has " + std::to_string(featurePoints - 1) +
      " values for " + std::to_string(featurePoints) + " points");
  auto beyond = vtkSmartPointer<vtkPolyData>::New();
  beyond->DeepCopy(features);
  const vtkIdType missing = featurePoints + 5;
  beyond->GetVerts()->InsertNextCell(1, &missing);
  vtkNew<vtkBaseTriangulation> pastTheEnd;
  pastTheEnd->SetInputData(0, mesh);
  pastTheEnd->SetFeaturesData(beyond);
  expectFailureNaming(pastTheEnd,
    "the cell refers to point " + std::to_string(missing) + ", but the features have " +
      std::to_string(featurePoints));

  auto quads = templateQuadMesh(mesh, features, 4);
  const std::string points = std::to_string(quads->GetNumberOfPoints() - 1) + " values for " +
    std::to_string(quads->GetNumberOfPoints()) + " points";
  for (const char* name : { "FeatureCurve", "BaseVertex" })
  {
    vtkNew<vtkQuadMeshSmoothing> smoothing;
    smoothing->SetInputData(0, withShortArray(quads, true, name));
    smoothing->SetSurfaceData(mesh);
    smoothing->SetFeaturesData(features);
    expectFailureNaming(smoothing, std::string("input 0's point data ") + name + " has " + points);
  }
  vtkNew<vtkQuadMeshQuality> quality;
  quality->SetInputData(0, withShortArray(quads, true, "FeatureCurve"));
  quality->SetSurfaceData(mesh);
  quality->SetFeaturesData(features);
  expectFailureNaming(quality, "input 0's point data FeatureCurve has " + points);

  // Without the features there is no alignment error to report (a 0 would read as a perfect one).
  vtkSmartPointer<vtkFieldData> withFeatures = qualityFieldData(quads, mesh, features, "hexnut");
  vtkSmartPointer<vtkFieldData> without = qualityFieldData(quads, mesh, nullptr, "hexnut");
  ASSERT_TRUE(withFeatures && without);
  EXPECT_NE(withFeatures->GetArray("RelativeFeatureAlignmentError"), nullptr);
  EXPECT_EQ(without->GetArray("RelativeFeatureAlignmentError"), nullptr);
  EXPECT_NE(without->GetArray("RelativeHausdorffDistance"), nullptr);
}

TEST(vtkQuadTemplateArrangement, SharedMeshes)
{
  const bool shared = forEachSharedCase(
    [](const std::string& name,
      vtkPolyData* mesh,
      vtkPolyData* features,
      const tqm::SurfaceMesh& surface)
    {
      auto q = templateQuadMesh(mesh, features, 4);
      ASSERT_GT(q->GetNumberOfCells(), 0) << name;
      // The default never leaves more triangles unpaired than the maximum cardinality matching.
      auto byCount =
        templateQuadMesh(mesh, features, 4, vtkQuadTemplateArrangement::MAXIMUM_CARDINALITY);
      EXPECT_EQ(q->GetFieldData()->GetArray("SingularCount")->GetComponent(0, 0),
        byCount->GetFieldData()->GetArray("SingularCount")->GetComponent(0, 0))
        << name;
      const QuadStats s = expectValidQuadMesh(
        q, surface.eulerCharacteristic(), surface.boundaryLoops().empty(), name);
      expectCurvesReproduced(q, mesh, features, 4, name);
      // Stage 4 on it: curves kept, no corner folded that was not, corners squarer.
      vtkNew<vtkQuadMeshSmoothing> smoothing;
      smoothing->SetInputData(0, q);
      smoothing->SetSurfaceData(mesh);
      smoothing->SetFeaturesData(features);
      ASSERT_EQ(smoothing->GetExecutive()->Update(), 1) << name;
      const QuadStats smoothed = expectValidQuadMesh(smoothing->GetOutput(),
        surface.eulerCharacteristic(),
        surface.boundaryLoops().empty(),
        name + ", smoothed");
      expectCurvesReproduced(smoothing->GetOutput(), mesh, features, 4, name + ", smoothed");
      EXPECT_LE(smoothed.FoldedCorners, s.FoldedCorners) << name;
      EXPECT_LT(smoothed.MeanAngleDeviation, s.MeanAngleDeviation) << name;
      // The quad mesh covers the surface: stage 2 gives squeezed patches sites, so no protrusion is
      // left out (armadillo's were 15 % of the diagonal away before).
      vtkNew<vtkQuadMeshQuality> quality;
      quality->SetInputConnection(0, smoothing->GetOutputPort());
      quality->SetSurfaceData(mesh);
      quality->SetFeaturesData(features);
      ASSERT_EQ(quality->GetExecutive()->Update(), 1) << name;
      vtkFieldData* fd = quality->GetOutput()->GetFieldData();
      const double hausdorff = fd->GetArray("RelativeHausdorffDistance")->GetComponent(0, 0);
      EXPECT_LT(hausdorff, name == "armadillo-sites48" ? 0.06 : 0.2) << name; // resolution 4
      EXPECT_LT(fd->GetArray("RelativeFeatureAlignmentError")->GetComponent(0, 0), 1e-6) << name;
      std::cout << name << ": smoothed: mean corner deviation " << smoothed.MeanAngleDeviation
                << " degrees, " << smoothed.FoldedCorners << " folded corners, Hausdorff "
                << 100.0 * hausdorff << " % of the diagonal\n";
      std::cout << name << ": " << q->GetNumberOfCells() << " quads, " << s.Extraordinary
                << " extraordinary vertices, mean corner deviation " << s.MeanAngleDeviation
                << " degrees, " << s.FoldedCorners << " folded corners\n";
    });
  if (!shared)
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
}

TEST(vtkQuadTemplateArrangement, RemovesDoublets)
{
  // The templates give an inner base vertex of four triangles whose two pairs' diagonals end
  // there two quads (a doublet): bunny-sites16 has one at an inserted site, where the two are
  // merged, fertility-sites24 two at the user's sites, which stay and get a third edge.
  vtkSmartPointer<vtkPolyData> mesh, features;
  std::string error;
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  for (const auto& [file, featureFile, expectMerged, expectRotated] :
    { std::tuple<const char*, const char*, int, int>{ "bunny.obj", "bunny-sites16", 1, 0 },
      std::tuple<const char*, const char*, int, int>{
        "fertility.off", "fertility-sites24", 0, 2 } })
  {
    const std::string name = featureFile;
    ASSERT_TRUE(readSharedCase({ file, featureFile }, mesh, features, error)) << error;
    vtkNew<vtkBaseTriangulation> base;
    base->SetInputData(0, mesh);
    base->SetFeaturesData(features);
    ASSERT_EQ(base->GetExecutive()->Update(), 1);
    vtkDataArray* inserted = base->GetOutput(0)->GetPointData()->GetArray("Inserted");
    ASSERT_NE(inserted, nullptr);
    // Per kind of base vertex (inserted or the user's), the interior points of valence 2.
    const auto doublets = [&](vtkPolyData* q)
    {
      std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
      std::vector<int> valence(q->GetNumberOfPoints(), 0);
      vtkIdType npts;
      const vtkIdType* pts;
      for (vtkIdType c = 0; c < q->GetNumberOfCells(); ++c)
      {
        q->GetCellPoints(c, npts, pts);
        for (int k = 0; k < npts; ++k)
        {
          ++valence[pts[k]];
          ++uses[std::minmax(pts[k], pts[(k + 1) % npts])];
        }
      }
      std::set<vtkIdType> boundary;
      for (const auto& [edge, count] : uses)
      {
        if (count == 1)
        {
          boundary.insert(edge.first);
          boundary.insert(edge.second);
        }
      }
      std::map<std::string, int> count;
      vtkDataArray* baseVertex = q->GetPointData()->GetArray("BaseVertex");
      for (vtkIdType v = 0; v < q->GetNumberOfPoints(); ++v)
      {
        if (valence[v] == 2 && !boundary.count(v))
        {
          const int b = static_cast<int>(baseVertex->GetComponent(v, 0));
          ++count[b < 0 ? "not a base vertex" : inserted->GetComponent(b, 0) ? "inserted" : "user"];
        }
      }
      return count;
    };
    vtkNew<vtkQuadTemplateArrangement> quads;
    quads->SetInputConnection(0, base->GetOutputPort(0));
    quads->SetPatchLayoutConnection(base->GetOutputPort(1));
    quads->SetRemoveDoublets(false);
    ASSERT_EQ(quads->GetExecutive()->Update(), 1);
    vtkSmartPointer<vtkPolyData> kept = vtkSmartPointer<vtkPolyData>::New();
    kept->DeepCopy(quads->GetOutput());
    std::map<std::string, int> before = doublets(kept);
    ASSERT_EQ(before["inserted"], expectMerged) << name;
    ASSERT_EQ(before["user"], expectRotated) << name;
    EXPECT_EQ(kept->GetFieldData()->GetArray("MergedDoubletCount")->GetComponent(0, 0), 0.0);

    quads->SetRemoveDoublets(true);
    ASSERT_EQ(quads->GetExecutive()->Update(), 1);
    vtkPolyData* merged = quads->GetOutput();
    std::map<std::string, int> after = doublets(merged);
    EXPECT_TRUE(after.empty()) << name << ": " << after.begin()->first;
    vtkFieldData* fd = merged->GetFieldData();
    EXPECT_EQ(fd->GetArray("MergedDoubletCount")->GetComponent(0, 0), expectMerged) << name;
    EXPECT_EQ(fd->GetArray("RotatedDoubletCount")->GetComponent(0, 0), expectRotated) << name;
    EXPECT_EQ(merged->GetNumberOfCells(), kept->GetNumberOfCells() - expectMerged) << name;
    EXPECT_EQ(merged->GetNumberOfPoints(), kept->GetNumberOfPoints() - expectMerged) << name;
    tqm::SurfaceMesh surface;
    ASSERT_TRUE(tqm::surfaceMeshFromPolyData(mesh, surface).ok());
    expectValidQuadMesh(merged,
      surface.eulerCharacteristic(),
      surface.boundaryLoops().empty(),
      name + ", no doublets");
  }
}

TEST(vtkQuadTemplateArrangement, WeightedMatchingGivesSquarerQuads)
{
  // The paper's Fig. 7 (with the paper's pairing, non-convex pairs allowed): pairing by the
  // orthogonality-planarity weight gives quads whose corners are closer to 90 degrees than pairing
  // by count alone; the default keeps the count's number of singular templates and is in between.
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  std::map<int, QuadStats> stats;
  std::map<int, int> singular;
  for (const int mode : { vtkQuadTemplateArrangement::MAXIMUM_CARDINALITY,
         vtkQuadTemplateArrangement::MAXIMUM_WEIGHT,
         vtkQuadTemplateArrangement::MAXIMUM_WEIGHT_OF_MAXIMUM_CARDINALITY })
  {
    auto q = templateQuadMesh(mesh, features, 4, mode, false);
    stats[mode] = expectValidQuadMesh(q, 0, true, "hexnut");
    singular[mode] =
      static_cast<int>(q->GetFieldData()->GetArray("SingularCount")->GetComponent(0, 0));
  }
  const double cardinality =
    stats[vtkQuadTemplateArrangement::MAXIMUM_CARDINALITY].MeanAngleDeviation;
  const double weight = stats[vtkQuadTemplateArrangement::MAXIMUM_WEIGHT].MeanAngleDeviation;
  const double both =
    stats[vtkQuadTemplateArrangement::MAXIMUM_WEIGHT_OF_MAXIMUM_CARDINALITY].MeanAngleDeviation;
  EXPECT_LT(weight, cardinality - 3.0);
  EXPECT_LT(both, cardinality);
  EXPECT_EQ(singular[vtkQuadTemplateArrangement::MAXIMUM_WEIGHT_OF_MAXIMUM_CARDINALITY],
    singular[vtkQuadTemplateArrangement::MAXIMUM_CARDINALITY]);
  EXPECT_GE(singular[vtkQuadTemplateArrangement::MAXIMUM_WEIGHT],
    singular[vtkQuadTemplateArrangement::MAXIMUM_CARDINALITY]);
}

TEST(vtkQuadTemplateArrangement, ConvexPairsGiveSquarerQuads)
{
  // Pairs whose quad would have a corner of nearly 180 degrees or more fold their template's grid;
  // leaving them unpaired (singular templates) gives squarer corners on the hex nut.
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  const QuadStats convex =
    expectValidQuadMesh(templateQuadMesh(mesh, features, 4, -1, true), 0, true, "convex");
  const QuadStats any =
    expectValidQuadMesh(templateQuadMesh(mesh, features, 4, -1, false), 0, true, "any");
  EXPECT_LT(convex.MeanAngleDeviation, any.MeanAngleDeviation - 2.0);
  EXPECT_LE(convex.FoldedCorners, any.FoldedCorners);
}

namespace
{
/// Stage 4 on `quads`, with the surface and features they were made for.
vtkSmartPointer<vtkQuadMeshSmoothing> smoothingOf(vtkPolyData* quads,
  vtkPolyData* mesh,
  vtkPolyData* features)
{
  auto smoothing = vtkSmartPointer<vtkQuadMeshSmoothing>::New();
  smoothing->SetInputData(0, quads);
  smoothing->SetSurfaceData(mesh);
  smoothing->SetFeaturesData(features);
  return smoothing;
}
} // namespace

TEST(vtkQuadMeshSmoothing, SmoothsWithoutFoldingAndKeepsTheCurves)
{
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  auto quads = templateQuadMesh(mesh, features, 4);
  const QuadStats before = expectValidQuadMesh(quads, 0, true, "hexnut, stage 3");
  auto smoothing = smoothingOf(quads, mesh, features);
  ASSERT_EQ(smoothing->GetExecutive()->Update(), 1);
  vtkPolyData* smoothed = smoothing->GetOutput();
  ASSERT_EQ(smoothed->GetNumberOfCells(), quads->GetNumberOfCells());
  const QuadStats after = expectValidQuadMesh(smoothed, 0, true, "hexnut, stage 4");
  EXPECT_LT(after.MeanAngleDeviation, before.MeanAngleDeviation - 3.0);
  EXPECT_LE(after.FoldedCorners, before.FoldedCorners);
  expectCurvesReproduced(smoothed, mesh, features, 4, "hexnut, stage 4");
  EXPECT_GT(smoothed->GetFieldData()->GetArray("SmoothingIterations")->GetComponent(0, 0), 0);
  std::ostringstream os;
  smoothing->Print(os);
  for (const char* name : { "NumberOfIterations: 60\n",
         "ConvergenceTolerance: 0.0075\n",
         "RelaxationFactor: 1\n",
         "MaxSurfaceDistance: 0.01\n",
         "RectangleWeight: 0.95\n",
         "SolveInterval: 2\n",
         "UntangleSweeps: 10\n",
         "UnfoldSweeps: 30\n",
         "PoorQuadJacobian: 0.5\n",
         "JacobianFloor: 0.02\n",
         "MinEdgeRatio: 0.1\n",
         "SnapTolerance: 0.01\n" })
  {
    EXPECT_NE(os.str().find(name), std::string::npos) << name;
  }
}

TEST(vtkQuadMeshSmoothing, TakesTheSurfaceAsStrips)
{
  // The surface as triangle strips is the same surface: stage 4 splits it and smooths as well on
  // it, and the statistics measure the same quads the same against it.
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  auto quads = templateQuadMesh(mesh, features, 4);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(mesh);
  stripper->Update();
  vtkPolyData* strips = stripper->GetOutput();
  ASSERT_EQ(strips->GetNumberOfPolys(), 0);
  auto fromTriangles = smoothingOf(quads, mesh, features);
  auto fromStrips = smoothingOf(quads, strips, features);
  ASSERT_EQ(fromTriangles->GetExecutive()->Update(), 1);
  ASSERT_EQ(fromStrips->GetExecutive()->Update(), 1);
  // Not the same bits: the triangles come in another order, which moves projections that land
  // on an edge to the other side, and smoothing takes it from there.
  vtkPolyData* smoothed = fromStrips->GetOutput();
  const QuadStats stripsStats = expectValidQuadMesh(smoothed, 0, true, "hexnut from strips");
  const QuadStats trianglesStats =
    expectValidQuadMesh(fromTriangles->GetOutput(), 0, true, "hexnut from triangles");
  EXPECT_NEAR(stripsStats.MeanAngleDeviation, trianglesStats.MeanAngleDeviation, 0.5);
  expectCurvesReproduced(smoothed, mesh, features, 4, "hexnut from strips, stage 4");
  vtkSmartPointer<vtkFieldData> onStrips = qualityFieldData(smoothed, strips, features, "strips");
  vtkSmartPointer<vtkFieldData> onTriangles =
    qualityFieldData(smoothed, mesh, features, "triangles");
  ASSERT_TRUE(onStrips && onTriangles);
  for (const char* name : { "RelativeHausdorffDistance", "RelativeFeatureAlignmentError" })
  {
    ASSERT_NE(onStrips->GetArray(name), nullptr) << name;
    EXPECT_NEAR(onStrips->GetArray(name)->GetComponent(0, 0),
      onTriangles->GetArray(name)->GetComponent(0, 0),
      1e-12)
      << name;
  }
  EXPECT_GT(onStrips->GetArray("RelativeHausdorffDistance")->GetComponent(0, 0), 0.0);
}

TEST(vtkQuadMeshSmoothing, SmoothsCoarseToFine)
{
  // The hex nut's templates at resolution 2, smoothed, split into 2 x 2 and smoothed again: the
  // quads of resolution 4, valid, with the curves reproduced (their new points on them), the
  // arrays carried over, and squarer than stage 3's at resolution 4.
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  auto coarse = templateQuadMesh(mesh, features, 2);
  auto fine = templateQuadMesh(mesh, features, 4);
  const QuadStats stage3 = expectValidQuadMesh(fine, 0, true, "hexnut, stage 3");
  auto smoothing = smoothingOf(coarse, mesh, features);
  smoothing->SetCoarseToFineSplit(2);
  ASSERT_EQ(smoothing->GetExecutive()->Update(), 1);
  vtkPolyData* split = smoothing->GetOutput();
  ASSERT_EQ(split->GetNumberOfCells(), 4 * coarse->GetNumberOfCells());
  EXPECT_EQ(split->GetNumberOfCells(), fine->GetNumberOfCells());
  EXPECT_EQ(split->GetNumberOfPoints(), fine->GetNumberOfPoints());
  const QuadStats after = expectValidQuadMesh(split, 0, true, "hexnut, coarse to fine");
  EXPECT_LT(after.MeanAngleDeviation, stage3.MeanAngleDeviation - 3.0);
  EXPECT_EQ(after.FoldedCorners, 0);
  expectCurvesReproduced(split, mesh, features, 4, "hexnut, coarse to fine");
  for (const char* name : { "BaseTriangle", "TemplateType", "TemplatePatch" })
  {
    vtkDataArray* array = split->GetCellData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetComponent(7, 0), coarse->GetCellData()->GetArray(name)->GetComponent(1, 0))
      << name << ": quad 1's four quads have its values";
  }
  vtkDataArray* base = split->GetPointData()->GetArray("BaseVertex");
  int baseVertices = 0;
  for (vtkIdType v = 0; v < split->GetNumberOfPoints(); ++v)
  {
    baseVertices += base->GetComponent(v, 0) >= 0;
  }
  vtkDataArray* coarseBase = coarse->GetPointData()->GetArray("BaseVertex");
  int coarseBaseVertices = 0;
  for (vtkIdType v = 0; v < coarse->GetNumberOfPoints(); ++v)
  {
    coarseBaseVertices += coarseBase->GetComponent(v, 0) >= 0;
  }
  EXPECT_EQ(baseVertices, coarseBaseVertices);
  vtkFieldData* fd = split->GetFieldData();
  EXPECT_GT(fd->GetArray("CoarseSmoothingIterations")->GetComponent(0, 0), 0);
  EXPECT_GT(fd->GetArray("SmoothingIterations")->GetComponent(0, 0), 0);
  EXPECT_LE(fd->GetArray("SmoothingIterations")->GetComponent(0, 0), 5) << "SplitIterations";
  // The corner sweeps: CornerSweeps on the coarse mesh, SplitCornerSweeps on the split one.
  EXPECT_GT(fd->GetArray("CoarseCornerSweeps")->GetComponent(0, 0), 10);
  EXPECT_LE(fd->GetArray("CoarseCornerSweeps")->GetComponent(0, 0), 20);
  EXPECT_GT(fd->GetArray("CornerSweeps")->GetComponent(0, 0), 0);
  EXPECT_LE(fd->GetArray("CornerSweeps")->GetComponent(0, 0), 10);
  EXPECT_NE(fd->GetArray("PairCount"), nullptr) << "stage 3's counts kept";
  // What the remesher judges an automatic split by: no fold, every surface vertex covered here;
  // either one wrong, and it falls short (unless nothing was split).
  EXPECT_EQ(fd->GetArray("CoarseToFineSplit")->GetComponent(0, 0), 2);
  EXPECT_EQ(fd->GetArray("InvertedQuads")->GetComponent(0, 0), 0);
  ASSERT_NE(fd->GetArray("UncoveredSamples"), nullptr);
  EXPECT_EQ(fd->GetArray("UncoveredSamples")->GetComponent(0, 0), 0);
  EXPECT_FALSE(vtkQuadMeshSmoothing::SplitFellShort(split));
  for (const char* name : { "InvertedQuads", "UncoveredSamples" })
  {
    vtkNew<vtkPolyData> judged;
    judged->ShallowCopy(split);
    vtkNew<vtkFieldData> counts;
    counts->DeepCopy(fd);
    counts->GetArray(name)->SetComponent(0, 0, 1);
    judged->SetFieldData(counts);
    EXPECT_TRUE(vtkQuadMeshSmoothing::SplitFellShort(judged)) << name;
    // The templates laid whole win with fewer folds, or as many where the split uncovered the
    // surface; the split mesh itself (no fold, all covered) is the whole one's stand-in.
    EXPECT_TRUE(vtkQuadMeshSmoothing::WholeIsBetter(judged, split)) << name;
    EXPECT_FALSE(vtkQuadMeshSmoothing::WholeIsBetter(split, judged)) << name;
    counts->GetArray("CoarseToFineSplit")->SetComponent(0, 0, 1);
    EXPECT_FALSE(vtkQuadMeshSmoothing::SplitFellShort(judged)) << name;
  }
  {
    // A fold both ways, the surface covered: the split stays.
    vtkNew<vtkPolyData> folded;
    folded->ShallowCopy(split);
    vtkNew<vtkFieldData> counts;
    counts->DeepCopy(fd);
    counts->GetArray("InvertedQuads")->SetComponent(0, 0, 1);
    folded->SetFieldData(counts);
    EXPECT_FALSE(vtkQuadMeshSmoothing::WholeIsBetter(folded, folded));
  }
  vtkNew<vtkQuadMeshQuality> quality;
  quality->SetInputData(0, split);
  quality->SetSurfaceData(mesh);
  ASSERT_EQ(quality->GetExecutive()->Update(), 1);
  EXPECT_GT(
    quality->GetOutput()->GetFieldData()->GetArray("MinScaledJacobian")->GetComponent(0, 0), 0.0);
  std::ostringstream os;
  smoothing->Print(os);
  EXPECT_NE(os.str().find("CoarseToFineSplit: 2\n"), std::string::npos);
  EXPECT_NE(os.str().find("SplitIterations: 5\n"), std::string::npos);
  EXPECT_NE(os.str().find("SplitCornerSweeps: 10\n"), std::string::npos);
  {
    auto fewer = smoothingOf(coarse, mesh, features);
    fewer->SetCoarseToFineSplit(2);
    fewer->SetSplitCornerSweeps(2);
    ASSERT_EQ(fewer->GetExecutive()->Update(), 1);
    vtkFieldData* counts = fewer->GetOutput()->GetFieldData();
    EXPECT_LE(counts->GetArray("CornerSweeps")->GetComponent(0, 0), 2);
    EXPECT_EQ(counts->GetArray("CoarseCornerSweeps")->GetComponent(0, 0),
      fd->GetArray("CoarseCornerSweeps")->GetComponent(0, 0))
      << "the coarse mesh's sweeps are CornerSweeps'";
  }

  // The remesher lays the templates at Resolution / CoarseToFineSplit, which must divide it.
  vtkNew<vtkTemplateQuadRemesher> remesher;
  remesher->SetInputData(0, mesh);
  remesher->SetFeaturesData(features);
  remesher->SetResolution(4);
  remesher->SetCoarseToFineSplit(2);
  ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
  EXPECT_EQ(remesher->GetOutput()->GetNumberOfCells(), fine->GetNumberOfCells());
  remesher->SetCoarseToFineSplit(3);
  vtkNew<ErrorCatcher> errors;
  errors->watch(remesher);
  EXPECT_EQ(remesher->GetExecutive()->Update(), 0);
  EXPECT_EQ(remesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_NE(
    errors->Messages.find("not a multiple of the coarse-to-fine split 3"), std::string::npos)
    << errors->Messages;
}

namespace
{
/// A copy of `data` with every point p at f(p) (in double precision).
vtkSmartPointer<vtkPolyData> withPointsMapped(vtkPolyData* data,
  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& f)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    Eigen::Vector3d p;
    data->GetPoint(i, p.data());
    points->InsertNextPoint(f(p).data());
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(data);
  copy->SetPoints(points);
  return copy;
}

/// The quad mesh's points, each divided by `factor`, and its quads.
void quadMeshOf(vtkPolyData* data,
  std::vector<Eigen::Vector3d>& points,
  std::vector<std::array<int, 4>>& quads,
  double factor = 1.0)
{
  ASSERT_TRUE(tqm::quadMeshFromPolyData(data, points, quads).ok());
  for (Eigen::Vector3d& p : points)
  {
    p /= factor;
  }
}
} // namespace

/// The remesher on the bundled hex nut, with its features.
vtkSmartPointer<vtkTemplateQuadRemesher> hexnutRemesher(vtkSmartPointer<vtkPolyData>& mesh,
  vtkSmartPointer<vtkPolyData>& features)
{
  mesh = readHexnut();
  features = readHexnutFeatures(mesh);
  auto remesher = vtkSmartPointer<vtkTemplateQuadRemesher>::New();
  remesher->SetInputData(0, mesh);
  remesher->SetFeaturesData(features);
  return remesher;
}

TEST(vtkTemplateQuadRemesher, OneFilterFromTrianglesToSmoothedQuads)
{
  vtkSmartPointer<vtkPolyData> mesh, features;
  const auto remesher = hexnutRemesher(mesh, features);
  ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
  vtkPolyData* q = remesher->GetOutput();
  const int n = static_cast<int>(q->GetFieldData()->GetArray("Resolution")->GetComponent(0, 0));
  EXPECT_EQ(n % 2, 0);
  // About half the input's vertices.
  EXPECT_GT(q->GetNumberOfPoints(), mesh->GetNumberOfPoints() / 4);
  EXPECT_LT(q->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  const QuadStats s = expectValidQuadMesh(q, 0, true, "hexnut remeshed");
  expectCurvesReproduced(q, mesh, features, n, "hexnut remeshed");
  // No inverted quad (vtkMeshQuality's scaled Jacobian): the untangling sweeps work out the folds
  // the averaging leaves.
  vtkNew<vtkQuadMeshQuality> quality;
  quality->SetInputData(0, q);
  quality->SetSurfaceData(mesh);
  ASSERT_EQ(quality->GetExecutive()->Update(), 1);
  EXPECT_EQ(
    quality->GetOutput()->GetFieldData()->GetArray("ScaledJacobianBelow0")->GetComponent(0, 0), 0);
  EXPECT_GT(
    quality->GetOutput()->GetFieldData()->GetArray("MinScaledJacobian")->GetComponent(0, 0), 0.0);
  // The strips' measure, vtkMeshQuality's edge ratio, counts what the sides say.
  vtkDataArray* ratios = quality->GetOutput()->GetCellData()->GetArray("EdgeRatio");
  ASSERT_NE(ratios, nullptr);
  EXPECT_DOUBLE_EQ(
    quality->GetOutput()->GetFieldData()->GetArray("MaxEdgeRatio")->GetComponent(0, 0),
    ratios->GetRange(0)[1]);
  EXPECT_EQ(quality->GetOutput()->GetFieldData()->GetArray("EdgeRatioAbove10")->GetComponent(0, 0),
    quadsLongerThan(q, 10.0));
  EXPECT_GE(ratios->GetRange(0)[0], 1.0);
  // No quad folded over a ridge (bent more than 90 degrees, which the scaled Jacobian need not
  // see): the hex nut's creases are all curves, so its quads bend only with the rounded hole.
  vtkDataArray* bends = quality->GetOutput()->GetCellData()->GetArray("Bend");
  ASSERT_NE(bends, nullptr);
  EXPECT_DOUBLE_EQ(quality->GetOutput()->GetFieldData()->GetArray("MaxBend")->GetComponent(0, 0),
    bends->GetRange(0)[1]);
  EXPECT_EQ(
    quality->GetOutput()->GetFieldData()->GetArray("FoldedOverQuads")->GetComponent(0, 0), 0);
  EXPECT_LT(bends->GetRange(0)[1], 20.0); // 9.2 degrees (2026-12-15)
  std::cout << "hexnut remeshed at resolution " << n << ": " << q->GetNumberOfCells() << " quads, "
            << s.MeanAngleDeviation << " degrees, " << s.FoldedCorners << " folded corners\n";
  std::ostringstream os;
  remesher->Print(os);
  EXPECT_NE(os.str().find("RectangleWeight: 0.95\n"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("RemoveDoublets: On\n"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("ShortEdgeRatio: 0.15\n"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("CornerSweeps: 20\n"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("MinEdgeRatio: 0.1\n"), std::string::npos) << os.str();
  // The corner sweeps reach stage 4 (they run all 20 here) and square the corners further; so
  // does the rectangle weight: without corner sweeps, plain averaging leaves the corners less
  // square.
  EXPECT_EQ(q->GetFieldData()->GetArray("CornerSweeps")->GetComponent(0, 0), 20);
  remesher->SetCornerSweeps(0);
  ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
  const QuadStats unswept = expectValidQuadMesh(remesher->GetOutput(), 0, true, "hexnut unswept");
  EXPECT_GT(unswept.MeanAngleDeviation, s.MeanAngleDeviation + 0.5);
  remesher->SetRectangleWeight(0.0);
  ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
  const QuadStats plain = expectValidQuadMesh(remesher->GetOutput(), 0, true, "hexnut averaged");
  EXPECT_GT(plain.MeanAngleDeviation, unswept.MeanAngleDeviation + 2.0);
  std::cout << "hexnut mean corner deviation: " << s.MeanAngleDeviation << " degrees, "
            << unswept.MeanAngleDeviation << " without corner sweeps, " << plain.MeanAngleDeviation
            << " averaged plainly\n";
  remesher->SetRectangleWeight(0.95);
  remesher->SetCornerSweeps(20);
  // A stage's error is the remesher's, with an empty output.
  remesher->AutoInsertSitesOff();
  vtkNew<ErrorCatcher> errors;
  errors->watch(remesher);
  EXPECT_EQ(remesher->GetExecutive()->Update(), 0);
  EXPECT_EQ(remesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_NE(errors->Messages.find("meet along 2 separate interfaces"), std::string::npos)
    << errors->Messages;
}

TEST(vtkTemplateQuadRemesher, GivesTheSameMeshOnAnyNumberOfThreads)
{
  // NumberOfThreads 1, 0 (every core: on ParaView's VTK, whose backend is sequential by default,
  // std::thread's for the stages' loops only) and 3 give the same points, bit for bit, and the
  // application's backend is the same after.
  vtkSmartPointer<vtkPolyData> mesh, features;
  const auto remesher = hexnutRemesher(mesh, features);
#if defined(VTK_SMP_ENABLE_STDTHREAD) && VTK_SMP_ENABLE_STDTHREAD
  const auto backendNow = []() { return std::string(vtkSMPTools::GetBackend()); };
#else
  const auto backendNow = []() { return std::string(); }; // VTK 9.1: one backend, TBB
#endif
  const std::string backend = backendNow();
  std::vector<std::vector<Eigen::Vector3d>> points;
  for (const int threads : { 1, 0, 3 })
  {
    remesher->SetNumberOfThreads(threads);
    ASSERT_EQ(remesher->GetExecutive()->Update(), 1) << threads << " threads";
    std::vector<std::array<int, 4>> quads;
    points.emplace_back();
    quadMeshOf(remesher->GetOutput(), points.back(), quads);
    EXPECT_EQ(backend, backendNow()) << threads << " threads";
  }
  ASSERT_FALSE(points[0].empty());
  EXPECT_TRUE(points[1] == points[0]);
  EXPECT_TRUE(points[2] == points[0]);
  std::ostringstream os;
  remesher->Print(os);
  EXPECT_NE(os.str().find("NumberOfThreads: 3\n"), std::string::npos) << os.str();
}

TEST(vtkTemplateQuadRemesher, GivesTheSameMeshInAnyUnits)
{
  // A model in other units (scaled by a power of two, which every product and quotient carries
  // exactly) gives the same mesh scaled, bit for bit. Stage 4 had lengths for thresholds: the
  // corner sweeps skipped steps shorter than 1e-12 (Eigen's isZero; the hex nut scaled by 2^-10
  // and 2^-20 differed), the coverage took pulls that short for none, the Chebyshev centre's
  // tolerance had an absolute floor (mech-holes-shark by 2^-10), and the untangling ranked quads
  // turned against the surface by their area in the model's units (mech-holes-shark by 2^-20).
  std::vector<
    std::pair<std::string, std::pair<vtkSmartPointer<vtkPolyData>, vtkSmartPointer<vtkPolyData>>>>
    cases;
  vtkSmartPointer<vtkPolyData> mesh = readHexnut();
  cases.push_back({ "hexnut", { mesh, readHexnutFeatures(mesh) } });
  if (!sharedFile("meshes/MANIFEST.md").empty())
  {
    vtkSmartPointer<vtkPolyData> features;
    std::string error;
    ASSERT_TRUE(
      readSharedCase({ "mech-holes-shark.off", "mech-holes-shark-sharp40" }, mesh, features, error))
      << error;
    cases.push_back({ "mech-holes-shark", { mesh, features } });
  }
  for (const auto& [name, input] : cases)
  {
    std::vector<Eigen::Vector3d> reference;
    std::vector<std::array<int, 4>> referenceQuads;
    for (const double factor : { 1.0, std::ldexp(1.0, -20), std::ldexp(1.0, 20) })
    {
      const auto scale = [&](vtkPolyData* data)
      { return withPointsMapped(data, [&](const Eigen::Vector3d& p) { return factor * p; }); };
      vtkNew<vtkTemplateQuadRemesher> remesher;
      remesher->SetInputData(0, scale(input.first));
      remesher->SetFeaturesData(scale(input.second));
      ASSERT_EQ(remesher->GetExecutive()->Update(), 1) << name << " scaled by " << factor;
      std::vector<Eigen::Vector3d> points;
      std::vector<std::array<int, 4>> quads;
      quadMeshOf(remesher->GetOutput(), points, quads, factor);
      if (factor == 1.0)
      {
        reference = points;
        referenceQuads = quads;
        ASSERT_FALSE(reference.empty()) << name;
        continue;
      }
      EXPECT_TRUE(quads == referenceQuads) << name << " scaled by " << factor;
      ASSERT_EQ(points.size(), reference.size()) << name << " scaled by " << factor;
      size_t differing = 0;
      for (size_t i = 0; i < points.size(); ++i)
      {
        differing += points[i] != reference[i];
      }
      EXPECT_EQ(differing, 0u) << name << " scaled by " << factor;
    }
  }
}

TEST(vtkTemplateQuadRemesher, SplitsLargeResolutionsCoarseToFine)
{
  // From resolution 24 on, CoarseToFineSplit 0 (the default) lays the templates 2 (from 32, 4)
  // times coarser, smooths them, splits every quad and smooths again: the fine templates' quads
  // (templates nest), as valid, and no squarer without the split.
  vtkSmartPointer<vtkPolyData> mesh, features;
  const auto remesher = hexnutRemesher(mesh, features);
  remesher->SetResolution(24);
  ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
  vtkNew<vtkPolyData> split;
  split->DeepCopy(remesher->GetOutput());
  vtkFieldData* fd = split->GetFieldData();
  EXPECT_EQ(fd->GetArray("CoarseToFineSplit")->GetComponent(0, 0), 2);
  EXPECT_EQ(fd->GetArray("Resolution")->GetComponent(0, 0), 24);
  EXPECT_NE(fd->GetArray("CoarseSmoothingIterations"), nullptr);
  EXPECT_EQ(remesher->GetSplitCornerSweeps(), 10);
  EXPECT_LE(fd->GetArray("CornerSweeps")->GetComponent(0, 0), remesher->GetSplitCornerSweeps());
  EXPECT_GT(
    fd->GetArray("CoarseCornerSweeps")->GetComponent(0, 0), remesher->GetSplitCornerSweeps());
  const QuadStats s = expectValidQuadMesh(split, 0, true, "hexnut split");
  expectCurvesReproduced(split, mesh, features, 24, "hexnut split");
  const vtkSmartPointer<vtkFieldData> measured =
    qualityFieldData(split, mesh, features, "hexnut split");
  ASSERT_NE(measured, nullptr);
  EXPECT_EQ(measured->GetArray("ScaledJacobianBelow0")->GetComponent(0, 0), 0);
  remesher->SetCoarseToFineSplit(1);
  ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
  vtkPolyData* whole = remesher->GetOutput();
  EXPECT_EQ(whole->GetFieldData()->GetArray("CoarseToFineSplit")->GetComponent(0, 0), 1);
  EXPECT_EQ(whole->GetNumberOfCells(), split->GetNumberOfCells());
  const QuadStats w = expectValidQuadMesh(whole, 0, true, "hexnut at 24");
  EXPECT_LE(s.MeanAngleDeviation, w.MeanAngleDeviation + 0.1);
  std::cout << "hexnut at resolution 24: " << split->GetNumberOfCells() << " quads, "
            << s.MeanAngleDeviation << " degrees split from 12, " << w.MeanAngleDeviation
            << " laid at 24\n";
  // The split mesh's corner sweeps are the remesher's SplitCornerSweeps.
  remesher->SetCoarseToFineSplit(0);
  remesher->SetSplitCornerSweeps(2);
  ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
  vtkFieldData* fewer = remesher->GetOutput()->GetFieldData();
  EXPECT_EQ(fewer->GetArray("CoarseToFineSplit")->GetComponent(0, 0), 2);
  EXPECT_LE(fewer->GetArray("CornerSweeps")->GetComponent(0, 0), 2);
  std::ostringstream os;
  remesher->Print(os);
  EXPECT_NE(os.str().find("SplitCornerSweeps: 2\n"), std::string::npos);
}

TEST(vtkQuadMeshSmoothing, NeverMergesTwoPoints)
{
  // On camelhead a few sweeps used to slide a boundary point onto the base vertex ending its
  // segment (a quad side of no length, which vtkMeshQuality does not count as inverted).
  vtkSmartPointer<vtkPolyData> mesh, features;
  if (!readCamelhead(mesh, features))
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  for (const int sweeps : { 3, 10 })
  {
    vtkNew<vtkTemplateQuadRemesher> remesher;
    remesher->SetInputData(0, mesh);
    remesher->SetFeaturesData(features);
    remesher->SetNumberOfIterations(sweeps);
    ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
    vtkPolyData* quads = remesher->GetOutput();
    Eigen::MatrixX3d V(quads->GetNumberOfPoints(), 3);
    for (vtkIdType i = 0; i < quads->GetNumberOfPoints(); ++i)
    {
      double p[3];
      quads->GetPoint(i, p);
      V.row(i) << p[0], p[1], p[2];
    }
    const tqm::Status distinct = tqm::SurfaceMesh::checkDistinctPositions(V);
    EXPECT_TRUE(distinct.ok()) << sweeps << " sweeps: " << distinct.message();
  }
}

TEST(vtkQuadMeshSmoothing, KeepsCoveringTips)
{
  // Camelhead's ears are thin sheets with sharp tips: averaging alone pulls the quads off them (the
  // surface ends several percent of the diagonal from the mesh); with the surface-distance limit
  // smoothing leaves the mesh no farther from any input vertex than 1 % or than stage 3 (untangled)
  // left it.
  vtkSmartPointer<vtkPolyData> mesh, features;
  if (!readCamelhead(mesh, features))
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  const auto hausdorff = [&](vtkAlgorithmOutput* quads)
  {
    vtkNew<vtkQuadMeshQuality> quality;
    quality->SetInputConnection(0, quads);
    quality->SetSurfaceData(mesh);
    EXPECT_EQ(quality->GetExecutive()->Update(), 1);
    return quality->GetOutput()
      ->GetFieldData()
      ->GetArray("RelativeHausdorffDistance")
      ->GetComponent(0, 0);
  };
  vtkNew<vtkTemplateQuadRemesher> unsmoothed;
  unsmoothed->SetInputData(0, mesh);
  unsmoothed->SetFeaturesData(features);
  unsmoothed->SetNumberOfIterations(0);
  const double before = hausdorff(unsmoothed->GetOutputPort());
  std::map<double, double> after;
  for (const double limit : { 0.0, 0.01 })
  {
    vtkNew<vtkQuadMeshSmoothing> smoothing;
    smoothing->SetInputConnection(0, unsmoothed->GetOutputPort());
    smoothing->SetSurfaceData(mesh);
    smoothing->SetFeaturesData(features);
    smoothing->SetMaxSurfaceDistance(limit);
    after[limit] = hausdorff(smoothing->GetOutputPort());
  }
  std::cout << "Hausdorff: stage 3 untangled " << 100.0 * before << " %, smoothed without a limit "
            << 100.0 * after[0.0] << " %, with " << 100.0 * after[0.01] << " %\n";
  EXPECT_GT(after[0.0], std::max(before, 0.01) + 0.01);
  EXPECT_LE(after[0.01], std::max(before, 0.01) * 1.05);
}

TEST(vtkQuadMeshSmoothing, UnfoldsQuadsFoldedOverRidges)
{
  // Rocker-arm's thin walls and crease ends leave quads folded over them (bent more than 90
  // degrees whichever diagonal splits them), which the scaled Jacobian passes: the unfolding
  // sweeps open most, with no quad inverted and the surface still covered.
  vtkSmartPointer<vtkPolyData> mesh, features;
  std::string error;
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  ASSERT_TRUE(readSharedCase({ "rocker-arm.off", "rocker-arm-sharp40" }, mesh, features, error))
    << error;
  const vtkSmartPointer<vtkPolyData> quads = templateQuadMesh(mesh, features, 8);
  ASSERT_NE(quads, nullptr);
  std::map<int, vtkSmartPointer<vtkFieldData>> measured;
  for (const int sweeps : { 0, 30 })
  {
    vtkNew<vtkQuadMeshSmoothing> smoothing;
    smoothing->SetInputData(0, quads);
    smoothing->SetSurfaceData(mesh);
    smoothing->SetFeaturesData(features);
    smoothing->SetUnfoldSweeps(sweeps);
    ASSERT_EQ(smoothing->GetExecutive()->Update(), 1);
    measured[sweeps] = qualityFieldData(smoothing->GetOutput(), mesh, features, "rocker-arm");
    ASSERT_NE(measured[sweeps], nullptr);
  }
  const auto value = [&](int sweeps, const char* name)
  { return measured[sweeps]->GetArray(name)->GetComponent(0, 0); };
  std::cout << "rocker-arm-sharp40 at resolution 8: " << value(0, "FoldedOverQuads")
            << " quads folded over a ridge, " << value(30, "FoldedOverQuads") << " unfolded\n";
  EXPECT_GE(value(0, "FoldedOverQuads"), 5);
  EXPECT_LE(value(30, "FoldedOverQuads"), value(0, "FoldedOverQuads") / 2);
  EXPECT_EQ(value(30, "ScaledJacobianBelow0"), 0);
  EXPECT_LE(value(30, "RelativeHausdorffDistance"), 0.01005);
}

TEST(vtkTemplateQuadRemesher, EverySharedCaseAtTheDefaultDensity)
{
  // The acceptance, case by case, at the automatic resolution: all-quad, manifold, closed
  // where the input is, the input's Euler characteristic, every curve reproduced, no inverted quad
  // (fandisk's concave corners between curves among them), and the surface within 1 % of the
  // diagonal of the quads (mech-holes-shark's boundary spike among them). No strips: none longer
  // than 1000 times its width (stage 4's SqueezeLimit; stage 3 makes none beyond 1:110 here, and
  // before the limit fandisk had one at 1:7300, rocker-arm-sharp40 one at 1:1250), at most 1.3 %
  // longer than 100 times and 11 % than 10 times (fandisk 16 and 327 of 3500, mech-holes-shark 33
  // and 144 of 2681, most of them in one fan of long quads on its flat side at x = 0.5, whose
  // count moves by a few with any change upstream: 21-33 since 2026-12-15; before stage 4's
  // MinEdgeRatio 546 and 1010, 279 and 494, every case some beyond 100, and they bought the CAD
  // models' low corner deviations: fandisk 6.16 degrees, mech-holes-shark 7.38). The mean
  // corner deviation stays within half a degree of today's (2026-12-16, the README's table; before
  // stage 4's rectangle pull it was 9.0-14.6 degrees on the organic models and rocker-arm, 21.5
  // and 26.3 on mech-holes-shark and fandisk, and the nine 3.9-9.7 before its corner sweeps).
  const bool shared = forEachSharedCase(
    [](const std::string& name,
      vtkPolyData* mesh,
      vtkPolyData* features,
      const tqm::SurfaceMesh& surface)
    {
      vtkNew<vtkTemplateQuadRemesher> remesher;
      remesher->SetInputData(0, mesh);
      remesher->SetFeaturesData(features);
      ASSERT_EQ(remesher->GetExecutive()->Update(), 1) << name;
      vtkPolyData* q = remesher->GetOutput();
      const int n = static_cast<int>(q->GetFieldData()->GetArray("Resolution")->GetComponent(0, 0));
      const QuadStats s = expectValidQuadMesh(
        q, surface.eulerCharacteristic(), surface.boundaryLoops().empty(), name);
      expectCurvesReproduced(q, mesh, features, n, name, true);
      const vtkSmartPointer<vtkFieldData> fd = qualityFieldData(q, mesh, features, name);
      ASSERT_NE(fd, nullptr);
      const double inverted = fd->GetArray("ScaledJacobianBelow0")->GetComponent(0, 0);
      const double hausdorff = fd->GetArray("RelativeHausdorffDistance")->GetComponent(0, 0);
      EXPECT_EQ(inverted, 0) << name;
      EXPECT_LE(hausdorff, 0.01005) << name;
      const vtkIdType quads = q->GetNumberOfCells();
      vtkDataArray* edgeRatio = fd->GetArray("EdgeRatioAbove10");
      ASSERT_NE(edgeRatio, nullptr) << name;
      EXPECT_LE(edgeRatio->GetComponent(0, 0), 0.11 * quads) << name;
      EXPECT_LE(quadsLongerThan(q, 100.0), 0.013 * quads) << name;
      EXPECT_EQ(quadsLongerThan(q, 1000.0), 0) << name;
      // Quads folded over a ridge (bent more than 90 degrees whichever diagonal splits them; the
      // scaled Jacobian passes them) are few: 0-3 on each case (rocker-arm-sharp 3 of 6418, across
      // thin walls; 17 before stage 4's unfolding sweeps).
      EXPECT_LE(fd->GetArray("FoldedOverQuads")->GetComponent(0, 0), 0.002 * quads) << name;
      const std::map<std::string, double> today = { { "armadillo-sites48", 3.66 },
        { "bunny-sites16", 4.46 },
        { "camelhead-sites12", 3.09 },
        { "eight-sites16", 3.01 },
        { "fandisk-sharp40", 7.72 },
        { "fertility-sites24", 5.90 },
        { "mech-holes-shark-sharp40", 7.96 },
        { "rocker-arm-sharp40", 5.75 },
        { "rocker-arm-sites24", 3.41 } };
      ASSERT_TRUE(today.count(name)) << name << ": a new case needs its deviation here";
      EXPECT_LT(s.MeanAngleDeviation, today.at(name) + 0.5) << name;
      EXPECT_LT(fd->GetArray("RelativeFeatureAlignmentError")->GetComponent(0, 0), 1e-6) << name;
      std::cout << name << ": " << q->GetNumberOfCells() << " quads, mean corner deviation "
                << s.MeanAngleDeviation << " degrees, " << inverted << " inverted, Hausdorff "
                << 100.0 * hausdorff << " %\n";
    });
  if (!shared)
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
}

TEST(vtkTemplateQuadRemesher, LeavesNoFoldWhenTheInputTurnsOrTheResolutionAdapts)
{
  // Fandisk's fold-free result at the default density used to be luck: turned by 10 or 70 degrees
  // (the same vertices and features), one quad of a thin singular template stayed inverted, and
  // with adaptive resolution two on fandisk and one on mech-holes-shark. Stage 4's joint repair of
  // the folds its untangling leaves (FoldRepairSweeps) opens them all. Turned by 25 degrees, a
  // dart of free points stayed pinned in a crumpled template over an unmarked crease and was
  // collapsed (CollapsedFolds); since a sample passes at once to the quad that covers it
  // (SurfaceCoverage::moved), the smoothing opens that one too, with or without the collapse (its
  // own tests are TestFoldedQuadCollapse's). Turned by 10, that fix also keeps the surface within
  // the 1 % (1.028 % before it).
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  const auto turned = [](vtkPolyData* data, double degrees)
  {
    // About z, then about x, by the same angle.
    const double a = vtkMath::RadiansFromDegrees(degrees);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
    return withPointsMapped(data, [&](const Eigen::Vector3d& p) { return R * p; });
  };
  struct Run
  {
    std::string File, Features;
    double Degrees;
    bool Adaptive;
    bool Collapse = true;
  };
  for (const Run& run : { Run{ "fandisk.off", "fandisk-sharp40", 10.0, false },
         Run{ "fandisk.off", "fandisk-sharp40", 25.0, false },
         Run{ "fandisk.off", "fandisk-sharp40", 25.0, false, false },
         Run{ "fandisk.off", "fandisk-sharp40", 70.0, false },
         Run{ "fandisk.off", "fandisk-sharp40", 0.0, true },
         Run{ "mech-holes-shark.off", "mech-holes-shark-sharp40", 0.0, true } })
  {
    const std::string name = run.Features + (run.Adaptive ? " adaptive" : "") + " turned by " +
      std::to_string(static_cast<int>(run.Degrees)) + (run.Collapse ? "" : ", folds kept");
    vtkSmartPointer<vtkPolyData> mesh, features;
    std::string error;
    ASSERT_TRUE(readSharedCase({ run.File, run.Features }, mesh, features, error)) << error;
    mesh = turned(mesh, run.Degrees);
    features = turned(features, run.Degrees);
    tqm::SurfaceMesh surface;
    ASSERT_TRUE(tqm::surfaceMeshFromPolyData(mesh, surface).ok()) << name;
    vtkNew<vtkTemplateQuadRemesher> remesher;
    remesher->SetInputData(0, mesh);
    remesher->SetFeaturesData(features);
    remesher->SetAdaptiveResolution(run.Adaptive);
    remesher->SetCollapseFolds(run.Collapse);
    ASSERT_EQ(remesher->GetExecutive()->Update(), 1) << name;
    vtkPolyData* q = remesher->GetOutput();
    expectValidQuadMesh(q, surface.eulerCharacteristic(), surface.boundaryLoops().empty(), name);
    EXPECT_EQ(q->GetFieldData()->GetArray("CollapsedFolds")->GetComponent(0, 0), 0) << name;
    const vtkSmartPointer<vtkFieldData> fd = qualityFieldData(q, mesh, features, name);
    ASSERT_NE(fd, nullptr);
    EXPECT_EQ(fd->GetArray("ScaledJacobianBelow0")->GetComponent(0, 0), 0) << name;
    EXPECT_LE(fd->GetArray("RelativeHausdorffDistance")->GetComponent(0, 0), 0.01005) << name;
    EXPECT_LT(fd->GetArray("RelativeFeatureAlignmentError")->GetComponent(0, 0), 1e-6) << name;
  }
}

TEST(vtkTemplateQuadRemesher, ReportsProgressWithinItsStages)
{
  // ParaView's progress bar: the stages' own progress, mapped into the remesher's, never going
  // back.
  auto mesh = readHexnut();
  vtkNew<vtkTemplateQuadRemesher> remesher;
  remesher->SetInputData(0, mesh);
  remesher->SetFeaturesData(readHexnutFeatures(mesh));
  std::vector<double> reported;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&reported);
  onProgress->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData)
    { static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData)); });
  remesher->AddObserver(vtkCommand::ProgressEvent, onProgress);
  ASSERT_EQ(remesher->GetExecutive()->Update(), 1);
  ASSERT_FALSE(reported.empty());
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_GT(std::set<double>(reported.begin(), reported.end()).size(), 10u)
    << "the stages' progress should reach the remesher's, not only their ends";
}
