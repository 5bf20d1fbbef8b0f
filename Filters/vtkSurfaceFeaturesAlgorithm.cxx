#include "vtkSurfaceFeaturesAlgorithm.h"

#include "PolyDataAdapters.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <utility>

vtkSurfaceFeaturesAlgorithm::vtkSurfaceFeaturesAlgorithm()
{
  this->SetNumberOfInputPorts(2);
}

int vtkSurfaceFeaturesAlgorithm::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkSurfaceFeaturesAlgorithm::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* featureData = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const auto clearOutputs = [outputVector]
  {
    for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
    {
      vtkPolyData::GetData(outputVector, port)->Initialize();
    }
  };
  clearOutputs();
  // Polygons and strips split first: the stages, and their outputs, are the triangles'.
  vtkSmartPointer<vtkPolyData> surface;
  tqm::TriangulatedCells cells;
  tqm::SurfaceMesh mesh;
  tqm::FeatureInput features;
  tqm::Status st = tqm::triangulatedSurface(input, surface, cells);
  st = st
    ? tqm::meshAndFeaturesFromPolyData(surface, featureData, this->SnapTolerance, mesh, features)
    : st;
  if (!st)
  {
    vtkErrorMacro(<< st.message());
    return 0;
  }
  if (cells.Dropped > 0)
  {
    vtkWarningMacro(<< cells.droppedNote());
  }
  if (!this->ExecuteStage(std::move(mesh), features, surface, output))
  {
    clearOutputs();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSurfaceFeaturesAlgorithm::WarnOfDegenerateFaces(const std::vector<int>& faces)
{
  if (!faces.empty())
  {
    vtkWarningMacro(<< faces.size() << " zero-area triangles (first: triangle " << faces[0]
                    << ") were left out of the Laplacian");
  }
}

void vtkSurfaceFeaturesAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SnapTolerance: " << this->SnapTolerance << "\n";
  os << indent << "ClampNegativeWeights: " << (this->ClampNegativeWeights ? "On" : "Off") << "\n";
}
