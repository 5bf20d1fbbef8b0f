#include "TestUtilities.h"

#include "MeshIO.h"
#include "PolyDataAdapters.h"
#include "SurfaceMesh.h"
#include "vtkBaseTriangulation.h"
#include "vtkFeatureJSONReader.h"
#include "vtkQuadTemplateArrangement.h"

#include <vtkCellArray.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <array>
#include <map>

#include <sys/stat.h>

namespace tqm::test
{

std::string dataFile(const std::string& relative)
{
  return std::string(TQM_DATA_DIR) + "/" + relative;
}

std::string sharedFile(const std::string& relative)
{
  const std::string path = std::string(TQM_SHARED_DATA_DIR) + "/" + relative;
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 ? path : std::string();
}

std::string scratchFile(const std::string& name)
{
  // One folder per test, so that tests running in parallel (ctest -j) never share a file.
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string folder = std::string(TQM_SCRATCH_DIR) + "/" +
    (test ? std::string(test->test_suite_name()) + "." + test->name() : std::string("common"));
  ::mkdir(TQM_SCRATCH_DIR, 0755);
  ::mkdir(folder.c_str(), 0755);
  return folder + "/" + name;
}

const std::vector<std::pair<std::string, std::string>>& sharedFeatureCases()
{
  static const std::vector<std::pair<std::string, std::string>> cases = { { "armadillo.off",
                                                                            "armadillo-sites48" },
    { "bunny.obj", "bunny-sites16" },
    { "camelhead.off", "camelhead-sites12" },
    { "eight.off", "eight-sites16" },
    { "fandisk.off", "fandisk-sharp40" },
    { "fertility.off", "fertility-sites24" },
    { "mech-holes-shark.off", "mech-holes-shark-sharp40" },
    { "rocker-arm.off", "rocker-arm-sharp40" },
    { "rocker-arm.off", "rocker-arm-sites24" } };
  return cases;
}

bool readSharedCase(const std::pair<std::string, std::string>& sharedCase,
  vtkSmartPointer<vtkPolyData>& mesh,
  vtkSmartPointer<vtkPolyData>& features,
  std::string& error)
{
  mesh = tqmesh::readMesh(sharedFile("meshes/" + sharedCase.first), error);
  features = mesh
    ? tqmesh::readFeatures(sharedFile("features/" + sharedCase.second + ".json"), mesh, error)
    : nullptr;
  return mesh && features;
}

bool forEachSharedCase(const std::function<void(const std::string& name,
    vtkPolyData* mesh,
    vtkPolyData* features,
    const tqm::SurfaceMesh& surface)>& visit)
{
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    return false;
  }
  for (const auto& sharedCase : sharedFeatureCases())
  {
    vtkSmartPointer<vtkPolyData> mesh, features;
    std::string error;
    tqm::SurfaceMesh surface;
    if (!readSharedCase(sharedCase, mesh, features, error))
    {
      ADD_FAILURE() << sharedCase.second << ": " << error;
    }
    else if (const tqm::Status st = tqm::surfaceMeshFromPolyData(mesh, surface); !st)
    {
      ADD_FAILURE() << sharedCase.second << ": " << st.message();
    }
    else
    {
      visit(sharedCase.second, mesh, features, surface);
    }
  }
  return true;
}

vtkSmartPointer<vtkPolyData> readHexnut()
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(dataFile("Models/hexnut.vtp").c_str());
  reader->Update();
  return reader->GetOutput();
}

vtkSmartPointer<vtkPolyData> readHexnutFeatures(vtkPolyData* mesh)
{
  vtkNew<vtkFeatureJSONReader> reader;
  reader->SetFileName(dataFile("Models/hexnut-features.json").c_str());
  reader->SetMeshData(mesh);
  reader->Update();
  return reader->GetOutput();
}

vtkSmartPointer<vtkPolyData> quadCube(int n, std::vector<int>& corners)
{
  std::map<std::array<int, 3>, vtkIdType> id;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  const auto point = [&](std::array<int, 3> p)
  {
    const auto [at, added] = id.emplace(p, points->GetNumberOfPoints());
    if (added)
    {
      points->InsertNextPoint(p[0], p[1], p[2]);
    }
    return at->second;
  };
  for (int a = 0; a < 3; ++a)
  {
    for (const int side : { 0, n })
    {
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          // Corners by the face's axes u = a + 1 and v = a + 2: counterclockwise around +a.
          std::array<vtkIdType, 4> quad;
          const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> p;
            p[a] = side;
            p[(a + 1) % 3] = i + du[c];
            p[(a + 2) % 3] = j + dv[c];
            quad[c] = point(p);
          }
          if (side == 0)
          {
            std::swap(quad[1], quad[3]); // facing -a
          }
          quads->InsertNextCell(4, quad.data());
        }
      }
    }
  }
  corners.clear();
  for (const int x : { 0, n })
  {
    for (const int y : { 0, n })
    {
      for (const int z : { 0, n })
      {
        corners.push_back(static_cast<int>(id.at({ x, y, z })));
      }
    }
  }
  auto cube = vtkSmartPointer<vtkPolyData>::New();
  cube->SetPoints(points);
  cube->SetPolys(quads);
  return cube;
}

void ErrorCatcher::Execute(vtkObject*, unsigned long, void* data)
{
  if (data)
  {
    this->Messages += static_cast<const char*>(data);
    this->Messages += "\n";
  }
}

void ErrorCatcher::watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this);
}

vtkSmartPointer<vtkPolyData> templateQuadMesh(vtkPolyData* mesh,
  vtkPolyData* features,
  int resolution,
  int mode,
  bool convexPairsOnly,
  bool adaptiveResolution)
{
  vtkNew<vtkBaseTriangulation> base;
  base->SetInputData(0, mesh);
  base->SetFeaturesData(features);
  vtkNew<vtkQuadTemplateArrangement> quads;
  quads->SetInputConnection(0, base->GetOutputPort(0));
  quads->SetPatchLayoutConnection(base->GetOutputPort(1));
  quads->SetResolution(resolution);
  quads->SetConvexPairsOnly(convexPairsOnly);
  quads->SetAdaptiveResolution(adaptiveResolution);
  quads->SetShortEdgeRatio(0.0);
  if (mode >= 0)
  {
    quads->SetMatchingMode(mode);
  }
  EXPECT_EQ(quads->GetExecutive()->Update(), 1);
  return quads->GetOutput();
}

} // namespace tqm::test
