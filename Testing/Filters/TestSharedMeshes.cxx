// Stage 1 on the real meshes in ../shared/data (skipped where that folder is absent).
#include "TestUtilities.h"

#include "vtkHarmonicCellDecomposition.h"

#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <set>

using namespace tqm::test;

namespace
{
vtkSmartPointer<vtkPolyData> decompose(const std::pair<std::string, std::string>& sharedCase,
  std::string& error,
  vtkSmartPointer<vtkPolyData>* featuresOut = nullptr)
{
  vtkSmartPointer<vtkPolyData> mesh, features;
  if (!readSharedCase(sharedCase, mesh, features, error))
  {
    return nullptr;
  }
  if (featuresOut)
  {
    *featuresOut = features;
  }
  vtkNew<vtkHarmonicCellDecomposition> filter;
  vtkNew<ErrorCatcher> errors;
  errors->watch(filter);
  filter->SetInputData(0, mesh);
  filter->SetFeaturesData(features);
  if (filter->GetExecutive()->Update() != 1)
  {
    error = errors->Messages;
    return nullptr;
  }
  return filter->GetOutput();
}
} // namespace

TEST(SharedMeshes, FertilityWithTwentyFourSites)
{
  if (sharedFile("features/fertility-sites24.json").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  std::string error;
  vtkSmartPointer<vtkPolyData> sites;
  auto out = decompose({ "fertility.off", "fertility-sites24" }, error, &sites);
  ASSERT_TRUE(out) << error;
  vtkDataArray* labels = out->GetPointData()->GetArray("FeatureLabel");
  std::set<int> seen;
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    seen.insert(static_cast<int>(labels->GetComponent(v, 0)));
  }
  EXPECT_EQ(seen.size(), 24u);
  EXPECT_EQ(*seen.begin(), 0);
  EXPECT_EQ(*seen.rbegin(), 23);
  vtkDataArray* ids = sites->GetPointData()->GetArray("MeshVertexId");
  for (vtkIdType s = 0; s < 24; ++s)
  {
    EXPECT_EQ(labels->GetComponent(static_cast<vtkIdType>(ids->GetComponent(s, 0)), 0), s)
      << "site " << s;
  }
  // Genus 4 with 24 sites: some cells wrap around handles, and the report must say so.
  EXPECT_GT(out->GetFieldData()->GetArray("NonDiskCellCount")->GetComponent(0, 0), 0);
  EXPECT_EQ(out->GetFieldData()->GetArray("ClosedBallProperty")->GetComponent(0, 0), 0);
}

TEST(SharedMeshes, EveryFeatureFileDecomposes)
{
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  for (const auto& sharedCase : sharedFeatureCases())
  {
    std::string error;
    auto out = decompose(sharedCase, error);
    ASSERT_TRUE(out) << sharedCase.second << ": " << error;
    EXPECT_GE(out->GetFieldData()->GetArray("FeatureCount")->GetComponent(0, 0), 4)
      << sharedCase.second;
    vtkDataArray* labels = out->GetPointData()->GetArray("FeatureLabel");
    EXPECT_GE(labels->GetRange()[0], 0) << sharedCase.second;
  }
}

TEST(SharedMeshes, NonManifoldCrankIsRejected)
{
  if (sharedFile("meshes/crank.off").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  std::string error;
  auto out = decompose({ "crank.off", "fertility-sites24" }, error);
  EXPECT_FALSE(out);
  EXPECT_NE(error.find("non-manifold edge"), std::string::npos) << error;
}
