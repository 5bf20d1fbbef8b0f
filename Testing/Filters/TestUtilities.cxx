#include "TestUtilities.h"

#include "MeshIO.h"
#include "PolyDataAdapters.h"
#include "SurfaceMesh.h"
#include "vtkBaseTriangulation.h"
#include "vtkFeatureJSONReader.h"
#include "vtkQuadTemplateArrangement.h"

#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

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
