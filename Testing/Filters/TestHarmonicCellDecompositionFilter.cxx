#include "TestUtilities.h"

#include "HarmonicCellDecomposition.h"
#include "PolyDataAdapters.h"
#include "vtkHarmonicCellDecomposition.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkStripper.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

using namespace tqm::test;

namespace
{
int fieldInt(vtkPolyData* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? static_cast<int>(a->GetComponent(0, 0)) : -1;
}

/// Runs the filter; returns the pipeline status.
int run(vtkHarmonicCellDecomposition* filter, vtkPolyData* mesh, vtkPolyData* features)
{
  filter->SetInputData(0, mesh);
  filter->SetFeaturesData(features);
  return filter->GetExecutive()->Update();
}

vtkSmartPointer<vtkPolyData> sitesAt(const std::vector<std::array<double, 3>>& points)
{
  auto features = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> verts;
  for (const auto& p : points)
  {
    const vtkIdType id = pts->InsertNextPoint(p.data());
    verts->InsertNextCell(1, &id);
  }
  features->SetPoints(pts);
  features->SetVerts(verts);
  return features;
}
} // namespace

TEST(vtkHarmonicCellDecomposition, LabelsTheBundledModel)
{
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  vtkNew<vtkHarmonicCellDecomposition> filter;
  ASSERT_EQ(run(filter, mesh, features), 1);
  vtkPolyData* out = filter->GetOutput();

  ASSERT_EQ(out->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  ASSERT_EQ(out->GetNumberOfCells(), mesh->GetNumberOfCells());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); i += 97)
  {
    double a[3], b[3];
    mesh->GetPoint(i, a);
    out->GetPoint(i, b);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(a[1], b[1]);
    EXPECT_EQ(a[2], b[2]);
  }
  // 3 sites, 18 straight curves and 2 circles cut into 3 segments each.
  const int n = fieldInt(out, "FeatureCount");
  EXPECT_EQ(n, 3 + 18 + 6);
  EXPECT_EQ(fieldInt(out, "ClosedBallProperty"), 1);
  EXPECT_EQ(fieldInt(out, "NonDiskCellCount"), 0);

  vtkDataArray* labels = out->GetPointData()->GetArray("FeatureLabel");
  vtkDataArray* max = out->GetPointData()->GetArray("HarmonicMax");
  vtkDataArray* constrained = out->GetPointData()->GetArray("FeatureVertex");
  ASSERT_TRUE(labels && max && constrained);
  EXPECT_EQ(out->GetPointData()->GetArray("HarmonicFields"), nullptr);
  std::set<int> seen;
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    const int label = static_cast<int>(labels->GetComponent(v, 0));
    ASSERT_GE(label, 0);
    ASSERT_LT(label, n);
    seen.insert(label);
    EXPECT_GE(max->GetComponent(v, 0), 1.0 / n - 1e-12);
    EXPECT_LE(max->GetComponent(v, 0), 1.0 + 1e-12);
    const int feature = static_cast<int>(constrained->GetComponent(v, 0));
    if (feature >= 0)
    {
      EXPECT_EQ(label, feature);
    }
  }
  EXPECT_EQ(static_cast<int>(seen.size()), n);
  // Sites are constrained to themselves: the file's three sites are features 0, 1, 2.
  vtkDataArray* ids = features->GetPointData()->GetArray("MeshVertexId");
  for (vtkIdType s = 0; s < 3; ++s)
  {
    EXPECT_EQ(labels->GetComponent(static_cast<vtkIdType>(ids->GetComponent(s, 0)), 0), s);
  }
  vtkDataArray* labelCount = out->GetCellData()->GetArray("LabelCount");
  ASSERT_NE(labelCount, nullptr);
  EXPECT_GE(labelCount->GetRange()[0], 1);
  EXPECT_LE(labelCount->GetRange()[1], 3);
  auto* names = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("FeatureNames"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(n - 1), "curve 19 (segment 3 of 3)");
}

TEST(vtkHarmonicCellDecomposition, OutputsAllFieldsOnRequest)
{
  auto mesh = readHexnut();
  vtkNew<vtkHarmonicCellDecomposition> filter;
  filter->ComputeHarmonicFieldsOn();
  ASSERT_EQ(run(filter, mesh, readHexnutFeatures(mesh)), 1);
  vtkDataArray* fields = filter->GetOutput()->GetPointData()->GetArray("HarmonicFields");
  ASSERT_NE(fields, nullptr);
  EXPECT_EQ(fields->GetNumberOfComponents(), 27);
  for (vtkIdType v = 0; v < fields->GetNumberOfTuples(); v += 53)
  {
    double sum = 0.0;
    for (int k = 0; k < 27; ++k)
    {
      sum += fields->GetComponent(v, k);
    }
    EXPECT_NEAR(sum, 1.0, 1e-10);
  }
}

TEST(vtkHarmonicCellDecomposition, SnapsSitesGivenByPosition)
{
  auto mesh = readHexnut();
  double p[3];
  std::vector<std::array<double, 3>> points;
  for (vtkIdType id : { 10, 800, 1600, 2400, 3200 })
  {
    mesh->GetPoint(id, p);
    points.push_back({ p[0] + 1e-4, p[1], p[2] });
  }
  vtkNew<vtkHarmonicCellDecomposition> filter;
  ASSERT_EQ(run(filter, mesh, sitesAt(points)), 1);
  vtkDataArray* constrained = filter->GetOutput()->GetPointData()->GetArray("FeatureVertex");
  EXPECT_EQ(constrained->GetComponent(10, 0), 0);
  EXPECT_EQ(constrained->GetComponent(3200, 0), 4);
}

TEST(vtkHarmonicCellDecomposition, RejectsPointsFarFromTheSurface)
{
  auto mesh = readHexnut();
  vtkNew<vtkHarmonicCellDecomposition> filter;
  vtkNew<ErrorCatcher> errors;
  errors->watch(filter);
  double a[3], b[3], c[3];
  mesh->GetPoint(10, a);
  mesh->GetPoint(800, b);
  mesh->GetPoint(1600, c);
  auto features =
    sitesAt({ { a[0], a[1], a[2] }, { b[0], b[1], b[2] }, { c[0], c[1], c[2] }, { 0, 0, 5 } });
  EXPECT_EQ(run(filter, mesh, features), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(errors->Messages.find("site 3: point (0, 0, 5) is"), std::string::npos)
    << errors->Messages;
  EXPECT_NE(errors->Messages.find("from the mesh, more than the tolerance"), std::string::npos);
}

TEST(vtkHarmonicCellDecomposition, SplitsPolygonsAndStripsIntoTriangles)
{
  // Quads are split as vtkTriangleFilter splits them (vtkPolygon's triangulation): the output is
  // the cube split so beforehand, cell for cell and label for label, and stays outward.
  std::vector<int> corners;
  const vtkSmartPointer<vtkPolyData> cube = quadCube(4, corners);
  std::vector<std::array<double, 3>> sites;
  for (int c : corners)
  {
    const double* p = cube->GetPoint(c);
    sites.push_back({ p[0], p[1], p[2] });
  }
  vtkNew<vtkTriangleFilter> split;
  split->SetInputData(cube);
  split->Update();
  vtkNew<vtkHarmonicCellDecomposition> fromQuads, fromTriangles;
  ASSERT_EQ(run(fromQuads, cube, sitesAt(sites)), 1);
  ASSERT_EQ(run(fromTriangles, split->GetOutput(), sitesAt(sites)), 1);
  const auto expectSameLabels = [](vtkPolyData* a, vtkPolyData* b)
  {
    ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
    vtkDataArray* la = a->GetPointData()->GetArray("FeatureLabel");
    vtkDataArray* lb = b->GetPointData()->GetArray("FeatureLabel");
    ASSERT_TRUE(la && lb);
    for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
    {
      ASSERT_EQ(la->GetComponent(v, 0), lb->GetComponent(v, 0)) << "point " << v;
    }
  };
  vtkPolyData* out = fromQuads->GetOutput();
  ASSERT_EQ(out->GetNumberOfPolys(), 2 * cube->GetNumberOfPolys());
  expectSameLabels(out, fromTriangles->GetOutput());
  auto triangle = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  vtkIdType t = 0;
  for (triangle->GoToFirstCell(); !triangle->IsDoneWithTraversal(); triangle->GoToNextCell(), ++t)
  {
    vtkIdType n;
    const vtkIdType* ids;
    triangle->GetCurrentCell(n, ids);
    ASSERT_EQ(n, 3);
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k)
    {
      out->GetPoint(ids[k], p[k].data());
    }
    const Eigen::Vector3d outward = (p[0] + p[1] + p[2]) / 3.0 - Eigen::Vector3d::Constant(2.0);
    EXPECT_GT((p[1] - p[0]).cross(p[2] - p[0]).dot(outward), 0.0) << "triangle " << t;
  }

  // Strips (with turns, which repeat a point) give the bundled model's own triangles, each turned
  // the same way round, in another order: the same labels.
  const vtkSmartPointer<vtkPolyData> hexnut = readHexnut();
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(hexnut);
  stripper->Update();
  vtkPolyData* strips = stripper->GetOutput();
  ASSERT_GT(strips->GetNumberOfStrips(), 0);
  ASSERT_LT(strips->GetNumberOfStrips(), hexnut->GetNumberOfPolys() / 4);
  vtkNew<vtkHarmonicCellDecomposition> fromStrips, fromHexnut;
  ASSERT_EQ(run(fromStrips, strips, readHexnutFeatures(hexnut)), 1);
  ASSERT_EQ(run(fromHexnut, hexnut, readHexnutFeatures(hexnut)), 1);
  const auto orientedTriangles = [](vtkPolyData* mesh)
  {
    std::vector<std::array<vtkIdType, 3>> triangles;
    auto cell = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    for (cell->GoToFirstCell(); !cell->IsDoneWithTraversal(); cell->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      cell->GetCurrentCell(n, ids);
      const int first = static_cast<int>(std::min_element(ids, ids + n) - ids);
      triangles.push_back({ ids[first], ids[(first + 1) % n], ids[(first + 2) % n] });
    }
    std::sort(triangles.begin(), triangles.end());
    return triangles;
  };
  EXPECT_EQ(orientedTriangles(fromStrips->GetOutput()), orientedTriangles(hexnut));
  expectSameLabels(fromStrips->GetOutput(), fromHexnut->GetOutput());
}

TEST(vtkHarmonicCellDecomposition, RejectsCellsThatAreNoSurface)
{
  // A quad that crosses itself cannot be split; a line cell is no part of a surface.
  std::vector<int> corners;
  vtkSmartPointer<vtkPolyData> cube = quadCube(2, corners);
  vtkNew<vtkCellArray> polys;
  auto quad = vtk::TakeSmartPointer(cube->GetPolys()->NewIterator());
  for (quad->GoToFirstCell(); !quad->IsDoneWithTraversal(); quad->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    quad->GetCurrentCell(n, ids);
    const vtkIdType crossed[4] = { ids[0], ids[2], ids[1], ids[3] };
    polys->InsertNextCell(4, quad->GetCurrentCellId() == 5 ? crossed : ids);
  }
  cube->SetPolys(polys);
  vtkNew<vtkHarmonicCellDecomposition> filter;
  vtkNew<ErrorCatcher> errors;
  errors->watch(filter);
  EXPECT_EQ(run(filter, cube, sitesAt({ { 0, 0, 0 } })), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(errors->Messages.find("cell 5 of the input mesh, a polygon with 4 points, cannot be "
                                  "split into triangles"),
    std::string::npos)
    << errors->Messages;

  const vtkSmartPointer<vtkPolyData> hexnut = readHexnut();
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  hexnut->SetLines(lines);
  errors->Messages.clear();
  EXPECT_EQ(run(filter, hexnut, readHexnutFeatures(hexnut)), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(errors->Messages.find("0 vertex, 1 line and 0 triangle-strip cells"), std::string::npos)
    << errors->Messages;
}

TEST(vtkHarmonicCellDecomposition, RejectsNonManifoldEdges)
{
  auto mesh = readHexnut();
  // A fin: a third triangle on the first triangle's first edge.
  vtkNew<vtkPolyData> finned;
  finned->DeepCopy(mesh);
  vtkIdType npts;
  const vtkIdType* pts;
  finned->GetCellPoints(0, npts, pts);
  const vtkIdType a = pts[0], b = pts[1];
  const vtkIdType tip = finned->GetPoints()->InsertNextPoint(5, 5, 5);
  const vtkIdType fin[3] = { a, b, tip };
  finned->GetPolys()->InsertNextCell(3, fin);
  vtkNew<vtkHarmonicCellDecomposition> filter;
  vtkNew<ErrorCatcher> errors;
  errors->watch(filter);
  EXPECT_EQ(run(filter, finned, readHexnutFeatures(mesh)), 0);
  EXPECT_NE(errors->Messages.find("non-manifold edge"), std::string::npos) << errors->Messages;
}

TEST(vtkHarmonicCellDecomposition, PrintsEveryParameter)
{
  vtkNew<vtkHarmonicCellDecomposition> filter;
  std::ostringstream os;
  filter->Print(os);
  for (const char* name : { "SnapTolerance: 0.01",
         "ComputeHarmonicFields: Off",
         "ClampNegativeWeights: On",
         "BlockSize: 0" })
  {
    EXPECT_NE(os.str().find(name), std::string::npos) << name;
  }
}

TEST(vtkHarmonicCellDecomposition, LabelsDoNotDependOnTheSolver)
{
  // The bundled model is symmetric, so several harmonic functions are exactly equal at some
  // vertices; the labels must come out the same whichever solver rounds them.
  auto mesh = readHexnut();
  tqm::SurfaceMesh surface;
  tqm::FeatureInput input;
  tqm::FeatureSet features;
  ASSERT_TRUE(tqm::surfaceMeshFromPolyData(mesh, surface).ok());
  ASSERT_TRUE(
    tqm::featureInputFromPolyData(readHexnutFeatures(mesh), mesh, surface, 0.01, input).ok());
  ASSERT_TRUE(tqm::buildFeatureSet(surface, input, features).ok());
  std::vector<int> reference;
  for (auto backend : { tqm::PositiveDefiniteSolver::Backend::EigenSimplicial,
         tqm::PositiveDefiniteSolver::Backend::CholmodSimplicial,
         tqm::PositiveDefiniteSolver::Backend::CholmodSupernodal })
  {
    tqm::HarmonicCellDecompositionOptions options;
    options.Backend = backend;
    options.BlockSize = backend == tqm::PositiveDefiniteSolver::Backend::CholmodSupernodal ? 5 : 16;
    tqm::HarmonicCellDecompositionResult result;
    ASSERT_TRUE(tqm::harmonicCellDecomposition(surface, features, options, result).ok());
    if (reference.empty())
    {
      reference = result.Label;
    }
    EXPECT_EQ(result.Label, reference) << tqm::toString(backend);
  }
}

TEST(vtkHarmonicCellDecomposition, SameInputSameOutput)
{
  // Two runs by two filters, written out: byte for byte the same (no timings, no hash order).
  auto mesh = readHexnut();
  auto features = readHexnutFeatures(mesh);
  std::string written[2];
  for (std::string& text : written)
  {
    vtkNew<vtkHarmonicCellDecomposition> filter;
    ASSERT_EQ(run(filter, mesh, features), 1);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(filter->GetOutput());
    writer->WriteToOutputStringOn();
    writer->SetDataModeToAscii();
    writer->Write();
    text = writer->GetOutputString();
  }
  EXPECT_FALSE(written[0].empty());
  EXPECT_TRUE(written[0] == written[1]);
}
