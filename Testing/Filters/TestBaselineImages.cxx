// Baseline-image tests: stage outputs rendered offscreen (under Xvfb) and compared with PNGs in
// Data/Baseline/ by vtkTesting's image difference, threshold kThreshold. On failure vtkTesting
// writes the test image and the difference image into the scratch folder next to the build. A
// missing baseline fails (vtkTesting would otherwise store the test image as the new baseline and
// pass).
#include "TestUtilities.h"

#include "Rendering.h"
#include "vtkBaseTriangulation.h"
#include "vtkHarmonicCellDecomposition.h"
#include "vtkTemplateQuadRemesher.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkTesting.h>

#include <gtest/gtest.h>

#include <sstream>
#include <sys/stat.h>

using namespace tqm::test;

namespace
{
constexpr double kThreshold = 0.05;

void compareWithBaseline(vtkRenderWindow* window, const std::string& name)
{
  const std::string baseline = dataFile("Baseline/" + name + ".png");
  struct stat info;
  if (::stat(baseline.c_str(), &info) != 0)
  {
    std::string error;
    const std::string candidate = scratchFile(name + ".png");
    tqmesh::writePNG(window, candidate, error);
    FAIL() << "missing baseline " << baseline << "; the image rendered now is " << candidate
           << " (check it, then copy it there)";
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-D");
  testing->AddArgument(TQM_DATA_DIR);
  testing->AddArgument("-V");
  testing->AddArgument(("Baseline/" + name + ".png").c_str());
  testing->AddArgument("-T");
  testing->AddArgument(scratchFile("").c_str());
  testing->SetRenderWindow(window);
  std::ostringstream log;
  const int result = testing->RegressionTest(kThreshold, log);
  EXPECT_EQ(result, vtkTesting::PASSED) << log.str();
}
} // namespace

TEST(BaselineImages, HexnutFeatureLabels)
{
  ASSERT_TRUE(tqmesh::haveDisplay())
    << "image tests need an X display: run ctest under xvfb-run -a";
  auto mesh = readHexnut();
  vtkNew<vtkHarmonicCellDecomposition> filter;
  filter->SetInputData(0, mesh);
  filter->SetFeaturesData(readHexnutFeatures(mesh));
  filter->Update();
  auto window = tqmesh::renderCellDecomposition(filter->GetOutput(), 600, 450);
  compareWithBaseline(window, "HexnutFeatureLabels");
}

TEST(BaselineImages, HexnutPatchLayout)
{
  ASSERT_TRUE(tqmesh::haveDisplay())
    << "image tests need an X display: run ctest under xvfb-run -a";
  auto mesh = readHexnut();
  vtkNew<vtkBaseTriangulation> filter;
  filter->SetInputData(0, mesh);
  filter->SetFeaturesData(readHexnutFeatures(mesh));
  filter->Update();
  ASSERT_GT(filter->GetPatchLayout()->GetNumberOfCells(), 0);
  auto window = tqmesh::renderPatchLayout(filter->GetPatchLayout(), 600, 450);
  compareWithBaseline(window, "HexnutPatchLayout");
}

TEST(BaselineImages, HexnutQuadMesh)
{
  ASSERT_TRUE(tqmesh::haveDisplay())
    << "image tests need an X display: run ctest under xvfb-run -a";
  auto mesh = readHexnut();
  auto quads = templateQuadMesh(mesh, readHexnutFeatures(mesh));
  ASSERT_GT(quads->GetNumberOfCells(), 0);
  auto window = tqmesh::renderQuadMesh(quads, 600, 450);
  compareWithBaseline(window, "HexnutQuadMesh");
}

namespace
{
vtkSmartPointer<vtkPolyData> remeshed(vtkPolyData* mesh, vtkPolyData* features)
{
  vtkNew<vtkTemplateQuadRemesher> remesher;
  remesher->SetInputData(0, mesh);
  remesher->SetFeaturesData(features);
  remesher->Update();
  return remesher->GetOutput();
}
} // namespace

TEST(BaselineImages, HexnutRemeshed)
{
  ASSERT_TRUE(tqmesh::haveDisplay())
    << "image tests need an X display: run ctest under xvfb-run -a";
  auto mesh = readHexnut();
  auto quads = remeshed(mesh, readHexnutFeatures(mesh));
  ASSERT_GT(quads->GetNumberOfCells(), 0);
  compareWithBaseline(tqmesh::renderQuadMesh(quads, 600, 450), "HexnutRemeshed");
}

TEST(BaselineImages, BunnyRemeshed)
{
  ASSERT_TRUE(tqmesh::haveDisplay())
    << "image tests need an X display: run ctest under xvfb-run -a";
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  vtkSmartPointer<vtkPolyData> mesh, features;
  std::string error;
  ASSERT_TRUE(readSharedCase({ "bunny.obj", "bunny-sites16" }, mesh, features, error)) << error;
  auto quads = remeshed(mesh, features);
  ASSERT_GT(quads->GetNumberOfCells(), 0);
  compareWithBaseline(tqmesh::renderQuadMesh(quads, 600, 450), "BunnyRemeshed");
}
