// vtkQuadTemplateArrangement: a thin adapter over tqm::arrangeTemplates and
// tqm::buildTemplateQuadMesh.
#include "vtkQuadTemplateArrangement.h"

#include "AdaptiveResolution.h"
#include "PolyDataAdapters.h"
#include "QuadDoublets.h"
#include "TemplateQuadMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkQuadTemplateArrangement);

namespace
{
/// T and its patches from vtkBaseTriangulation's outputs.
tqm::Status domainFromPolyData(vtkPolyData* T, vtkPolyData* patches, tqm::BaseDomain& domain)
{
  domain = tqm::BaseDomain();
  if (!T || !patches || T->GetNumberOfPolys() == 0 || patches->GetNumberOfPolys() == 0)
  {
    return tqm::Status::Error(
      "both inputs are needed: the base triangulation (vtkBaseTriangulation "
      "output 0) and its patch layout (output 1)");
  }
  vtkDataArray* curve = T->GetCellData()->GetArray("CurveId");
  vtkDataArray* coordinates = patches->GetPointData()->GetArray("BaseCoordinates");
  vtkDataArray* triangle = patches->GetCellData()->GetArray("BaseTriangle");
  if (!curve || !coordinates || coordinates->GetNumberOfComponents() != 3 || !triangle)
  {
    return tqm::Status::Error("input 0 needs cell data CurveId, input 1 point data BaseCoordinates "
                              "(3 components) and cell data BaseTriangle");
  }
  tqm::Status st =
    tqm::checkValueCount(curve, T->GetNumberOfCells(), "input 0's cell data CurveId", "cells");
  st = st
    ? tqm::checkValueCount(
        coordinates, patches->GetNumberOfPoints(), "input 1's point data BaseCoordinates", "points")
    : st;
  st = st ? tqm::checkValueCount(
              triangle, patches->GetNumberOfCells(), "input 1's cell data BaseTriangle", "cells")
          : st;
  if (!st)
  {
    return st;
  }
  for (vtkIdType p = 0; p < T->GetNumberOfPoints(); ++p)
  {
    domain.Vertices.emplace_back(T->GetPoint(p));
  }
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < T->GetNumberOfCells(); ++c)
  {
    T->GetCellPoints(c, npts, pts);
    if (npts == 2)
    {
      domain.Edges.push_back(
        { static_cast<int>(std::min(pts[0], pts[1])), static_cast<int>(std::max(pts[0], pts[1])) });
      domain.EdgeCurve.push_back(static_cast<int>(curve->GetComponent(c, 0)));
    }
    else if (npts == 3)
    {
      domain.Triangles.push_back(
        { static_cast<int>(pts[0]), static_cast<int>(pts[1]), static_cast<int>(pts[2]) });
    }
    else
    {
      return tqm::Status::Error(
        "cell " + std::to_string(c) + " of T is neither an edge nor a triangle");
    }
  }
  for (vtkIdType p = 0; p < patches->GetNumberOfPoints(); ++p)
  {
    domain.PatchPoints.emplace_back(patches->GetPoint(p));
    domain.PatchCoordinates.emplace_back(coordinates->GetComponent(p, 0),
      coordinates->GetComponent(p, 1),
      coordinates->GetComponent(p, 2));
  }
  for (vtkIdType c = 0; c < patches->GetNumberOfCells(); ++c)
  {
    patches->GetCellPoints(c, npts, pts);
    if (npts != 3)
    {
      return tqm::Status::Error("patch cell " + std::to_string(c) + " is not a triangle");
    }
    domain.PatchFaces.push_back(
      { static_cast<int>(pts[0]), static_cast<int>(pts[1]), static_cast<int>(pts[2]) });
    domain.PatchFaceTriangle.push_back(static_cast<int>(triangle->GetComponent(c, 0)));
  }
  return domain.prepare();
}

/// Per point of the quads: whether removeDoublets must keep it (on a curve, or a base vertex that
/// is a user's feature: one T's "Inserted" point data does not mark, or any without that array).
std::vector<char> heldPoints(const tqm::QuadMesh& q, vtkPolyData* T)
{
  vtkDataArray* inserted = T->GetPointData()->GetArray("Inserted");
  std::vector<char> held(q.Points.size(), 0);
  for (size_t v = 0; v < q.Points.size(); ++v)
  {
    const int b = q.PointBaseVertex[v];
    held[v] = q.PointCurve[v] != -1 ||
      (b >= 0 && !(inserted && b < inserted->GetNumberOfTuples() && inserted->GetComponent(b, 0)));
  }
  return held;
}

void fillOutput(const tqm::QuadMesh& q,
  const tqm::TemplateArrangement& arrangement,
  const tqm::DoubletReport& doublets,
  vtkPolyData* output)
{
  std::vector<int> type;
  for (size_t c = 0; c < q.Quads.size(); ++c)
  {
    type.push_back(static_cast<int>(q.QuadTemplateType[c]));
  }
  output->SetPoints(tqm::pointsOf(q.Points));
  output->SetPolys(tqm::quadCellsOf(q.Quads));
  output->GetCellData()->AddArray(tqm::intArray("BaseTriangle", q.QuadTriangle));
  output->GetCellData()->AddArray(tqm::intArray("TemplateType", type));
  output->GetCellData()->AddArray(tqm::intArray("TemplatePatch", q.QuadTemplate));
  output->GetPointData()->AddArray(tqm::intArray("FeatureCurve", q.PointCurve));
  output->GetPointData()->AddArray(tqm::intArray("BaseVertex", q.PointBaseVertex));
  output->GetFieldData()->AddArray(tqm::intValue("PairCount", arrangement.PairCount));
  output->GetFieldData()->AddArray(tqm::intValue("SingularCount", arrangement.SingularCount));
  output->GetFieldData()->AddArray(tqm::intValue("MergedDoubletCount", doublets.Merged));
  output->GetFieldData()->AddArray(tqm::intValue("RotatedDoubletCount", doublets.Rotated));
  output->GetFieldData()->AddArray(tqm::intValue(
    "ExtraordinaryVertexCount", tqm::extraordinaryPointCount(q.Points.size(), q.Quads)));
}
} // namespace

vtkQuadTemplateArrangement::vtkQuadTemplateArrangement()
{
  this->SetNumberOfInputPorts(2);
}

int vtkQuadTemplateArrangement::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkQuadTemplateArrangement::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  tqm::BaseDomain domain;
  tqm::Status st = domainFromPolyData(
    vtkPolyData::GetData(inputVector[0]), vtkPolyData::GetData(inputVector[1]), domain);
  std::vector<std::array<int, 2>> aligned;
  for (size_t e = 0; e < domain.Edges.size(); ++e)
  {
    if (domain.EdgeCurve[e] != -1)
    {
      aligned.push_back(domain.Edges[e]);
    }
  }
  tqm::TemplateArrangementOptions options;
  options.Mode = static_cast<tqm::MatchingMode>(this->MatchingMode);
  options.Mu = this->Mu;
  options.Lambda = this->Lambda;
  options.ConvexPairsOnly = this->ConvexPairsOnly;
  tqm::TemplateArrangement arrangement;
  st = st
    ? tqm::arrangeTemplates(
        domain.Vertices, domain.Triangles, domain.cornerAngles(), aligned, options, arrangement)
    : st;
  this->UpdateProgress(0.3);
  tqm::QuadMesh quads;
  if (st)
  {
    // Quad edges per edge of T: by length, or the resolution but on short edges.
    const std::vector<double> length = domain.edgeLengths();
    const std::vector<int>& partner = arrangement.Partner;
    std::vector<int> segments;
    st = this->AdaptiveResolution
      ? tqm::adaptiveResolution(
          domain.Triangles, domain.Edges, length, partner, this->Resolution, segments)
      : tqm::shortEdgeResolution(domain.Triangles,
          domain.Edges,
          length,
          partner,
          this->Resolution,
          this->ShortEdgeRatio,
          segments);
    st = st ? tqm::buildTemplateQuadMesh(domain, arrangement, segments, quads) : st;
  }
  if (!st)
  {
    vtkErrorMacro(<< st.message());
    return 0;
  }
  const tqm::DoubletReport doublets = this->RemoveDoublets
    ? tqm::removeDoublets(quads, heldPoints(quads, vtkPolyData::GetData(inputVector[0])))
    : tqm::DoubletReport();
  fillOutput(quads, arrangement, doublets, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkQuadTemplateArrangement::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = {
    "MaximumCardinality", "MaximumWeight", "MaximumWeightOfMaximumCardinality"
  };
  os << indent << "MatchingMode: " << modes[this->MatchingMode] << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "AdaptiveResolution: " << (this->AdaptiveResolution ? "On" : "Off") << "\n";
  os << indent << "ShortEdgeRatio: " << this->ShortEdgeRatio << "\n";
  os << indent << "Mu: " << this->Mu << "\n";
  os << indent << "Lambda: " << this->Lambda << "\n";
  os << indent << "ConvexPairsOnly: " << (this->ConvexPairsOnly ? "On" : "Off") << "\n";
  os << indent << "RemoveDoublets: " << (this->RemoveDoublets ? "On" : "Off") << "\n";
}
