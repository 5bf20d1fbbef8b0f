// vtkBaseTriangulation: a thin adapter over tqm::constructBaseTriangulation.
#include "vtkBaseTriangulation.h"

#include "BaseTriangulationConstruction.h"
#include "DecompositionFieldData.h"
#include "PolyDataAdapters.h"
#include "SMPParallelFor.h"
#include "SurfaceMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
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
#include <utility>

vtkStandardNewMacro(vtkBaseTriangulation);

namespace
{
/// T as polydata: points, edges as lines (with CurveId), triangles (with Flipped).
void fillOutput(const tqm::BaseTriangulationResult& result, vtkPolyData* output)
{
  const tqm::BaseTriangulation& T = result.Triangulation;
  const std::set<int> inserted(result.InsertedSites.begin(), result.InsertedSites.end());
  // Inserted sites come after the user's sites in the final numbering: report the user's.
  const int added = static_cast<int>(result.InsertedSites.size());
  const int userSites = result.Features.siteCount() - added;
  const auto userIndex = [&](int feature)
  { return feature < userSites ? feature : (feature < userSites + added ? -1 : feature - added); };
  const vtkIdType nv = static_cast<vtkIdType>(T.Vertices.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  std::vector<int> featureIndex(nv), insertedFlag(nv);
  vtkNew<vtkIdTypeArray> meshVertex;
  meshVertex->SetName("MeshVertexId");
  meshVertex->SetNumberOfTuples(nv);
  for (vtkIdType b = 0; b < nv; ++b)
  {
    const tqm::BaseVertex& v = T.Vertices[b];
    const Eigen::RowVector3d p = result.Mesh.positions().row(v.MeshVertex);
    points->SetPoint(b, p(0), p(1), p(2));
    featureIndex[b] = userIndex(v.Feature);
    insertedFlag[b] = inserted.count(v.MeshVertex) ? 1 : 0;
    meshVertex->SetValue(b, v.MeshVertex);
  }
  vtkNew<vtkCellArray> lines, polys;
  const vtkIdType ne = static_cast<vtkIdType>(T.Edges.size());
  std::vector<int> curveId(ne + T.Triangles.size(), -1); // -1 on the triangles
  std::vector<int> flipped(ne + T.Triangles.size(), 0);  // 0 on the lines
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const vtkIdType ids[2] = { T.Edges[e][0], T.Edges[e][1] };
    lines->InsertNextCell(2, ids);
    curveId[e] =
      T.EdgeOnBoundary[e] ? -2 : (T.EdgeFeature[e] < 0 ? -1 : userIndex(T.EdgeFeature[e]));
  }
  for (size_t t = 0; t < T.Triangles.size(); ++t)
  {
    const vtkIdType ids[3] = { T.Triangles[t][0], T.Triangles[t][1], T.Triangles[t][2] };
    polys->InsertNextCell(3, ids);
    flipped[ne + t] = T.TriangleFace[t] < 0; // made by an edge flip, not read off the cells
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->SetPolys(polys);
  output->GetPointData()->AddArray(tqm::intArray("FeatureIndex", featureIndex));
  output->GetPointData()->AddArray(meshVertex);
  output->GetPointData()->AddArray(tqm::intArray("Inserted", insertedFlag));
  output->GetCellData()->AddArray(tqm::intArray("CurveId", curveId));
  output->GetCellData()->AddArray(tqm::intArray("Flipped", flipped));
  output->GetFieldData()->AddArray(
    tqm::intValue("InsertedSiteCount", static_cast<int>(result.InsertedSites.size())));
  output->GetFieldData()->AddArray(tqm::intValue("Rounds", result.Rounds));
  output->GetFieldData()->AddArray(tqm::intValue("Refinements", result.Refinements));
  output->GetFieldData()->AddArray(tqm::intValue("FlipCount", result.Layout.Flips));
  output->GetFieldData()->AddArray(tqm::intValue("EulerCharacteristic", T.eulerCharacteristic()));
}
/// The patch layout as polydata: one patch vertex per surface vertex and patch.
void fillPatchOutput(const tqm::PatchLayout& layout, vtkPolyData* output)
{
  const vtkIdType nv = static_cast<vtkIdType>(layout.PatchVertexOrigin.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  vtkNew<vtkIdTypeArray> origin;
  origin->SetName("OriginalPointId");
  origin->SetNumberOfTuples(nv);
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetName("BaseCoordinates");
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const int o = layout.PatchVertexOrigin[v];
    points->SetPoint(v, layout.Positions[o].data());
    origin->SetValue(v, o);
    for (int c = 0; c < 3; ++c)
    {
      coordinates->SetComponent(v, c, layout.PatchVertexCoordinates(v, c));
    }
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(layout.PatchFaces.size(), 3 * layout.PatchFaces.size());
  for (const auto& f : layout.PatchFaces)
  {
    const vtkIdType ids[3] = { f[0], f[1], f[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->AddArray(origin);
  output->GetPointData()->AddArray(coordinates);
  output->GetCellData()->AddArray(tqm::intArray("BaseTriangle", layout.FacePatch));
  output->GetCellData()->AddArray(tqm::intArray("InputTriangle", layout.FaceOrigin));
  output->GetFieldData()->AddArray(
    tqm::intValue("InvertedTriangleCount", layout.InvertedFaceCount));
}
} // namespace

vtkBaseTriangulation::vtkBaseTriangulation()
{
  this->SetNumberOfOutputPorts(2);
}

vtkPolyData* vtkBaseTriangulation::GetPatchLayout()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkBaseTriangulation::ExecuteStage(tqm::SurfaceMesh mesh,
  const tqm::FeatureInput& features,
  vtkPolyData*,
  vtkPolyData* output)
{
  this->InitialLaplacianSeconds = this->InitialFactorizationSeconds = this->InitialSolveSeconds =
    0.0;
  this->HarmonicSeconds = this->TriangulationSeconds = this->InsertionSeconds = 0.0;
  this->LayoutSeconds = 0.0; // a failed run reports none
  this->Flips = 0;
  if (!mesh.orientedConsistently())
  {
    vtkErrorMacro(<< "the input mesh is not consistently oriented: "
                  << mesh.describeMisorientation()
                  << " (vtkPolyDataNormals orients a surface that has two sides)");
    return 0;
  }
  tqm::BaseTriangulationOptions options;
  options.AutoInsertSites = this->AutoInsertSites;
  options.MaxRounds = this->MaxRounds;
  options.MaxRefinements = this->MaxRefinements;
  options.MaxPatchAreaRatio = this->MaxPatchAreaRatio;
  options.FlipAngle = this->FlipAngle;
  options.Parallel = tqm::smpParallelFor(this->NumberOfThreads);
  options.Harmonic.Laplacian.ClampNegativeWeights = this->ClampNegativeWeights;
  tqm::BaseTriangulationResult result;
  const tqm::Status st = tqm::constructBaseTriangulation(std::move(mesh),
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
  if (!result.FlipFailure.empty())
  {
    vtkWarningMacro(<< "T is left without edge flips: " << result.FlipFailure);
  }
  fillOutput(result, output);
  fillPatchOutput(result.Layout, this->GetPatchLayout());
  // The user's own decomposition, before any site was inserted, for reports (tqmesh's) that would
  // otherwise run stage 1 again.
  if (!result.First.Label.empty())
  {
    tqm::addDecompositionFieldData(
      output->GetFieldData(), result.First.Topology, result.First.Features, "Initial");
  }
  this->WarnOfDegenerateFaces(result.First.DegenerateFaces);
  this->InitialLaplacianSeconds = result.First.LaplacianSeconds;
  this->InitialFactorizationSeconds = result.First.FactorSeconds;
  this->InitialSolveSeconds = result.First.SolveSeconds;
  this->HarmonicSeconds = result.HarmonicSeconds;
  this->TriangulationSeconds = result.TriangulationSeconds;
  this->InsertionSeconds = result.InsertionSeconds;
  this->LayoutSeconds = result.LayoutSeconds;
  this->Flips = result.Layout.Flips;
  return 1;
}

void vtkBaseTriangulation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AutoInsertSites: " << (this->AutoInsertSites ? "On" : "Off") << "\n";
  os << indent << "MaxRounds: " << this->MaxRounds << "\n";
  os << indent << "MaxRefinements: " << this->MaxRefinements << "\n";
  os << indent << "MaxPatchAreaRatio: " << this->MaxPatchAreaRatio << "\n";
  os << indent << "FlipAngle: " << this->FlipAngle << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Flips: " << this->Flips << "\n";
  os << indent << "InitialLaplacianSeconds: " << this->InitialLaplacianSeconds << "\n";
  os << indent << "InitialFactorizationSeconds: " << this->InitialFactorizationSeconds << "\n";
  os << indent << "InitialSolveSeconds: " << this->InitialSolveSeconds << "\n";
  os << indent << "HarmonicSeconds: " << this->HarmonicSeconds << "\n";
  os << indent << "TriangulationSeconds: " << this->TriangulationSeconds << "\n";
  os << indent << "InsertionSeconds: " << this->InsertionSeconds << "\n";
  os << indent << "LayoutSeconds: " << this->LayoutSeconds << "\n";
}
