// vtkHarmonicCellDecomposition: a thin adapter. ExecuteStage resolves the features, calls
// tqm::harmonicCellDecomposition and tqm::decompositionTopology, and attaches their results as
// named arrays.
#include "vtkHarmonicCellDecomposition.h"

#include "DecompositionTopology.h"
#include "HarmonicCellDecomposition.h"
#include "FeatureSet.h"
#include "PolyDataAdapters.h"
#include "SurfaceMesh.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <sstream>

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

/// One sentence per obstacle to taking the dual as a base triangulation.
std::vector<std::string> describeProblems(const tqm::DecompositionTopology& topology,
  const tqm::FeatureSet& features)
{
  std::vector<std::string> problems;
  for (size_t c = 0; c < topology.Cells.size(); ++c)
  {
    const tqm::CellTopology& cell = topology.Cells[c];
    std::ostringstream s;
    s << "cell " << c << " (" << features.describe(static_cast<int>(c)) << ") ";
    if (cell.VertexCount == 0)
    {
      s << "is empty: the segment is a single edge between the ends of other features";
      problems.push_back(s.str());
    }
    else if (!cell.isDisk())
    {
      s << "is not a disk: " << cell.ComponentCount << " component(s), Euler characteristic "
        << cell.EulerCharacteristic;
      problems.push_back(s.str());
    }
  }
  for (size_t j = 0; j < topology.Junctions.size(); ++j)
  {
    const tqm::Junction& junction = topology.Junctions[j];
    if (junction.Labels.size() != 3)
    {
      std::ostringstream s;
      s << "junction " << j << " (" << junction.Faces.size() << " triangles, first "
        << junction.Faces[0] << ") touches " << junction.Labels.size() << " cells:";
      for (int label : junction.Labels)
      {
        s << ' ' << label;
      }
      problems.push_back(s.str());
    }
  }
  for (const tqm::Interface& i : topology.Interfaces)
  {
    if (i.PieceCount > 1)
    {
      std::ostringstream s;
      s << "cells " << i.CellA << " and " << i.CellB << " meet along " << i.PieceCount
        << " separate interfaces";
      problems.push_back(s.str());
    }
  }
  return problems;
}

void attachTopology(vtkPolyData* output,
  const tqm::DecompositionTopology& topology,
  const tqm::FeatureSet& features)
{
  output->GetCellData()->AddArray(tqm::intArray("LabelCount", topology.FaceLabelCount));
  output->GetCellData()->AddArray(tqm::intArray("JunctionId", topology.FaceJunction));

  vtkFieldData* fd = output->GetFieldData();
  fd->AddArray(tqm::intValue("FeatureCount", features.size()));
  vtkNew<vtkStringArray> names;
  names->SetName("FeatureNames");
  for (int i = 0; i < features.size(); ++i)
  {
    names->InsertNextValue(features.describe(i));
  }
  fd->AddArray(names);
  vtkNew<vtkStringArray> notes;
  notes->SetName("FeatureNotes");
  for (const std::string& note : features.Notes)
  {
    notes->InsertNextValue(note);
  }
  fd->AddArray(notes);

  std::vector<int> vertexCount, componentCount, euler, disk, junctionCells;
  for (const tqm::CellTopology& cell : topology.Cells)
  {
    vertexCount.push_back(cell.VertexCount);
    componentCount.push_back(cell.ComponentCount);
    euler.push_back(cell.EulerCharacteristic);
    disk.push_back(cell.isDisk() ? 1 : 0);
  }
  for (const tqm::Junction& junction : topology.Junctions)
  {
    junctionCells.push_back(static_cast<int>(junction.Labels.size()));
  }
  fd->AddArray(tqm::intArray("CellVertexCount", vertexCount));
  fd->AddArray(tqm::intArray("CellComponentCount", componentCount));
  fd->AddArray(tqm::intArray("CellEulerCharacteristic", euler));
  fd->AddArray(tqm::intArray("CellIsDisk", disk));
  fd->AddArray(tqm::intArray("JunctionCellCount", junctionCells));

  vtkNew<vtkIntArray> repeated;
  repeated->SetName("RepeatedInterfaces");
  repeated->SetNumberOfComponents(2);
  for (const tqm::Interface& i : topology.Interfaces)
  {
    if (i.PieceCount > 1)
    {
      const int pair[2] = { i.CellA, i.CellB };
      repeated->InsertNextTypedTuple(pair);
    }
  }
  fd->AddArray(repeated);
  fd->AddArray(tqm::intValue("NonDiskCellCount", topology.nonDiskCellCount()));
  fd->AddArray(tqm::intValue("NonTriangularJunctionCount", topology.nonTriangularJunctionCount()));
  fd->AddArray(tqm::intValue("RepeatedInterfaceCount", topology.repeatedInterfaceCount()));
  fd->AddArray(tqm::intValue("ClosedBallProperty", topology.closedBallProperty() ? 1 : 0));

  vtkNew<vtkStringArray> problems;
  problems->SetName("TopologyProblems");
  for (const std::string& p : describeProblems(topology, features))
  {
    problems->InsertNextValue(p);
  }
  fd->AddArray(problems);
}

} // namespace

int vtkHarmonicCellDecomposition::ExecuteStage(const tqm::SurfaceMesh& mesh,
  const tqm::FeatureInput& featureInput,
  vtkPolyData* input,
  vtkPolyData* output)
{
  if (!mesh.orientedConsistently())
  {
    vtkWarningMacro(<< "the input mesh is not consistently oriented; later stages need it to be");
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
  if (!result.DegenerateFaces.empty())
  {
    vtkWarningMacro(<< result.DegenerateFaces.size() << " zero-area triangles (first: triangle "
                    << result.DegenerateFaces[0] << ") were left out of the Laplacian");
  }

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
}
