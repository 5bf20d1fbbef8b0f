// vtkBaseTriangulation: a thin adapter over tqm::constructBaseTriangulation.
#include "vtkBaseTriangulation.h"

#include "BaseTriangulationConstruction.h"
#include "SurfaceMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <set>

vtkStandardNewMacro(vtkBaseTriangulation);

namespace
{
vtkSmartPointer<vtkIntArray> intArray(const char* name, vtkIdType size)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(size);
  return array;
}

/// T as polydata: points, edges as lines (with CurveId), triangles.
void fillOutput(const tqm::BaseTriangulationResult& result, vtkPolyData* output)
{
  const tqm::BaseTriangulation& T = result.Triangulation;
  const std::set<int> inserted(result.InsertedSites.begin(), result.InsertedSites.end());
  const vtkIdType nv = static_cast<vtkIdType>(T.Vertices.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  auto featureIndex = intArray("FeatureIndex", nv);
  auto insertedFlag = intArray("Inserted", nv);
  vtkNew<vtkIdTypeArray> meshVertex;
  meshVertex->SetName("MeshVertexId");
  meshVertex->SetNumberOfTuples(nv);
  for (vtkIdType b = 0; b < nv; ++b)
  {
    const tqm::BaseVertex& v = T.Vertices[b];
    const Eigen::RowVector3d p = result.Mesh.positions().row(v.MeshVertex);
    points->SetPoint(b, p(0), p(1), p(2));
    featureIndex->SetValue(b, v.Feature);
    insertedFlag->SetValue(b, inserted.count(v.MeshVertex) ? 1 : 0);
    meshVertex->SetValue(b, v.MeshVertex);
  }
  vtkNew<vtkCellArray> lines, polys;
  const vtkIdType ne = static_cast<vtkIdType>(T.Edges.size());
  auto curveId = intArray("CurveId", ne + static_cast<vtkIdType>(T.Triangles.size()));
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const vtkIdType ids[2] = { T.Edges[e][0], T.Edges[e][1] };
    lines->InsertNextCell(2, ids);
    curveId->SetValue(e, T.EdgeOnBoundary[e] ? -2 : T.EdgeFeature[e]);
  }
  for (size_t t = 0; t < T.Triangles.size(); ++t)
  {
    const vtkIdType ids[3] = { T.Triangles[t][0], T.Triangles[t][1], T.Triangles[t][2] };
    polys->InsertNextCell(3, ids);
    curveId->SetValue(ne + static_cast<vtkIdType>(t), -1);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->SetPolys(polys);
  output->GetPointData()->AddArray(featureIndex);
  output->GetPointData()->AddArray(meshVertex);
  output->GetPointData()->AddArray(insertedFlag);
  output->GetCellData()->AddArray(curveId);
  auto count = [](const char* name, int value)
  {
    auto a = intArray(name, 1);
    a->SetValue(0, value);
    return a;
  };
  output->GetFieldData()->AddArray(
    count("InsertedSiteCount", static_cast<int>(result.InsertedSites.size())));
  output->GetFieldData()->AddArray(count("Rounds", result.Rounds));
  output->GetFieldData()->AddArray(count("Refinements", result.Refinements));
  output->GetFieldData()->AddArray(count("EulerCharacteristic", T.eulerCharacteristic()));
}
} // namespace

int vtkBaseTriangulation::ExecuteStage(const tqm::SurfaceMesh& mesh,
  const tqm::FeatureInput& features,
  vtkPolyData*,
  vtkPolyData* output)
{
  if (!mesh.orientedConsistently())
  {
    vtkErrorMacro(<< "the input mesh is not consistently oriented (use vtkPolyDataNormals)");
    return 0;
  }
  tqm::BaseTriangulationOptions options;
  options.AutoInsertSites = this->AutoInsertSites;
  options.MaxRounds = this->MaxRounds;
  options.MaxRefinements = this->MaxRefinements;
  options.Harmonic.Laplacian.ClampNegativeWeights = this->ClampNegativeWeights;
  tqm::BaseTriangulationResult result;
  const tqm::Status st = tqm::constructBaseTriangulation(mesh,
    features,
    options,
    result,
    [this](double progress)
    {
      this->UpdateProgress(0.95 * progress);
      return !this->GetAbortExecute();
    });
  if (!st)
  {
    vtkErrorMacro(<< st.message());
    return 0;
  }
  fillOutput(result, output);
  return 1;
}

void vtkBaseTriangulation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AutoInsertSites: " << (this->AutoInsertSites ? "On" : "Off") << "\n";
  os << indent << "MaxRounds: " << this->MaxRounds << "\n";
  os << indent << "MaxRefinements: " << this->MaxRefinements << "\n";
}
