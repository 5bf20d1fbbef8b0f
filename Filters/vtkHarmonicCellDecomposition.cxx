// vtkHarmonicCellDecomposition: a thin adapter. ExecuteStage resolves the features, calls
// tqm::harmonicCellDecomposition and tqm::decompositionTopology, and attaches their results as
// named arrays.
#include "vtkHarmonicCellDecomposition.h"

#include "DecompositionFieldData.h"
#include "DecompositionTopology.h"
#include "HarmonicCellDecomposition.h"
#include "FeatureSet.h"
#include "PolyDataAdapters.h"
#include "SurfaceMesh.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkHarmonicCellDecomposition);

namespace
{

void attachPointData(vtkPolyData* output,
  const tqm::FeatureSet& features,
  const tqm::HarmonicCellDecompositionResult& result,
  bool withFields)
{
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(tqm::intArray("FeatureLabel", result.Label));
  pd->AddArray(tqm::intArray("FeatureVertex", features.VertexFeature));
  vtkNew<vtkDoubleArray> max;
  max->SetName("HarmonicMax");
  max->SetNumberOfTuples(static_cast<vtkIdType>(result.Max.size()));
  for (size_t v = 0; v < result.Max.size(); ++v)
  {
    max->SetValue(static_cast<vtkIdType>(v), result.Max[v]);
  }
  pd->AddArray(max);
  pd->SetActiveScalars("FeatureLabel");
  if (withFields)
  {
    vtkNew<vtkDoubleArray> fields;
    fields->SetName("HarmonicFields");
    fields->SetNumberOfComponents(static_cast<int>(result.Fields.cols()));
    fields->SetNumberOfTuples(result.Fields.rows());
    for (Eigen::Index v = 0; v < result.Fields.rows(); ++v)
    {
      for (Eigen::Index k = 0; k < result.Fields.cols(); ++k)
      {
        fields->SetTypedComponent(v, static_cast<int>(k), result.Fields(v, k));
      }
    }
    pd->AddArray(fields);
  }
}

void attachTopology(vtkPolyData* output,
  const tqm::DecompositionTopology& topology,
  const tqm::FeatureSet& features)
{
  output->GetCellData()->AddArray(tqm::intArray("LabelCount", topology.FaceLabelCount));
  output->GetCellData()->AddArray(tqm::intArray("JunctionId", topology.FaceJunction));
  tqm::addDecompositionFieldData(output->GetFieldData(), topology, features);
}

} // namespace

int vtkHarmonicCellDecomposition::ExecuteStage(tqm::SurfaceMesh mesh,
  const tqm::FeatureInput& featureInput,
  vtkPolyData* input,
  vtkPolyData* output)
{
  this->LaplacianSeconds = 0.0; // a failed run reports none
  this->FactorizationSeconds = 0.0;
  this->SolveSeconds = 0.0;
  if (!mesh.orientedConsistently())
  {
    vtkWarningMacro(<< "the input mesh is not consistently oriented ("
                    << mesh.describeMisorientation() << "); later stages need it to be");
  }
  tqm::FeatureSet features;
  tqm::Status st = tqm::buildFeatureSet(mesh, featureInput, features);
  if (!st)
  {
    vtkErrorMacro(<< "invalid features: " << st.message());
    return 0;
  }
  this->UpdateProgress(0.05);

  // Solve the harmonic problems and label the vertices.
  tqm::HarmonicCellDecompositionOptions options;
  options.Laplacian.ClampNegativeWeights = this->ClampNegativeWeights;
  options.BlockSize = this->BlockSize;
  options.KeepFields = this->ComputeHarmonicFields;
  tqm::HarmonicCellDecompositionResult result;
  st = tqm::harmonicCellDecomposition(mesh,
    features,
    options,
    result,
    [this](double progress)
    {
      this->UpdateProgress(0.05 + 0.85 * progress);
      return !this->GetAbortExecute();
    });
  if (!st)
  {
    vtkErrorMacro(<< "harmonic decomposition failed: " << st.message());
    return 0;
  }
  this->WarnOfDegenerateFaces(result.DegenerateFaces);

  // Analyse the decomposition and attach everything.
  tqm::DecompositionTopology topology;
  tqm::decompositionTopology(mesh, result.Label, features.size(), topology);
  output->CopyStructure(input);
  attachPointData(output, features, result, this->ComputeHarmonicFields);
  attachTopology(output, topology, features);
  this->LaplacianSeconds = result.LaplacianSeconds;
  this->FactorizationSeconds = result.FactorSeconds;
  this->SolveSeconds = result.SolveSeconds;
  return 1;
}

void vtkHarmonicCellDecomposition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeHarmonicFields: " << (this->ComputeHarmonicFields ? "On" : "Off") << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "LaplacianSeconds: " << this->LaplacianSeconds << "\n";
  os << indent << "FactorizationSeconds: " << this->FactorizationSeconds << "\n";
  os << indent << "SolveSeconds: " << this->SolveSeconds << "\n";
}
