// vtkQuadMeshQuality: vtkMeshQuality for the per-quad measures, tqm::quadMeshStatistics for the
// rest.
#include "vtkQuadMeshQuality.h"

#include "FeatureSet.h"
#include "PolyDataAdapters.h"
#include "QuadMeshStatistics.h"
#include "SMPParallelFor.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkQuadMeshQuality);

namespace
{
/// One vtkMeshQuality quad measure, chosen by its SetQuadQualityMeasureTo...() (the enumeration
/// differs between VTK 9.1 and 9.2), as a named cell array.
vtkSmartPointer<vtkDataArray> quadMeasure(vtkPolyData* quads,
  void (vtkMeshQuality::*chooseMeasure)(),
  const char* name)
{
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(quads);
  (quality->*chooseMeasure)();
  quality->Update();
  vtkSmartPointer<vtkDataArray> values =
    vtkDataArray::SafeDownCast(quality->GetOutput()->GetCellData()->GetArray("Quality"));
  if (values)
  {
    values->SetName(name);
  }
  return values;
}
} // namespace

vtkQuadMeshQuality::vtkQuadMeshQuality()
{
  this->SetNumberOfInputPorts(3);
}

int vtkQuadMeshQuality::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkQuadMeshQuality::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* quads = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* featureData = vtkPolyData::GetData(inputVector[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> cells;
  if (tqm::Status st = tqm::quadMeshFromPolyData(quads, points, cells); !st)
  {
    vtkErrorMacro(<< st.message());
    return 0;
  }

  // The surface (polygons and strips split into triangles) and the curves' paths, when given.
  vtkSmartPointer<vtkPolyData> triangles;
  tqm::SurfaceMesh mesh;
  std::vector<std::vector<Eigen::Vector3d>> curves;
  std::vector<int> pointCurve(points.size(), -1);
  const bool measuredAgainstSurface =
    surface && surface->GetNumberOfPolys() + surface->GetNumberOfStrips() > 0;
  bool measuredAgainstFeatures = false;
  if (measuredAgainstSurface)
  {
    tqm::TriangulatedCells surfaceCells;
    tqm::Status st = tqm::triangulatedSurface(surface, triangles, surfaceCells);
    st = st ? tqm::surfaceMeshFromPolyData(triangles, mesh) : st;
    tqm::FeatureInput input;
    tqm::FeatureSet features;
    vtkDataArray* curve = quads->GetPointData()->GetArray("FeatureCurve");
    measuredAgainstFeatures = featureData && curve;
    if (st && measuredAgainstFeatures)
    {
      st = tqm::checkValueCount(curve,
        static_cast<vtkIdType>(points.size()),
        "input 0's point data FeatureCurve",
        "points");
      st = st
        ? tqm::featureInputFromPolyData(featureData, triangles, mesh, this->SnapTolerance, input)
        : st;
      st = st ? tqm::buildFeatureSet(mesh, input, features) : st;
      curves = st ? features.paths(mesh.positions()) : curves;
      for (size_t v = 0; st && v < points.size(); ++v)
      {
        const int c = static_cast<int>(curve->GetComponent(static_cast<vtkIdType>(v), 0));
        pointCurve[v] = c >= 0 && c < features.size() ? c : -1;
      }
    }
    if (!st)
    {
      vtkErrorMacro(<< st.message());
      return 0;
    }
  }
  tqm::QuadMeshStatistics s;
  if (measuredAgainstSurface)
  {
    tqm::quadMeshStatistics(points, cells, mesh, pointCurve, curves, s, tqm::smpParallelFor());
  }
  else
  {
    tqm::SurfaceMesh none;
    tqm::quadMeshStatistics(points, cells, none, pointCurve, curves, s);
  }

  vtkSmartPointer<vtkDataArray> jacobian =
    quadMeasure(quads, &vtkMeshQuality::SetQuadQualityMeasureToScaledJacobian, "ScaledJacobian");
  vtkSmartPointer<vtkDataArray> minAngle =
    quadMeasure(quads, &vtkMeshQuality::SetQuadQualityMeasureToMinAngle, "MinAngle");
  vtkSmartPointer<vtkDataArray> maxAngle =
    quadMeasure(quads, &vtkMeshQuality::SetQuadQualityMeasureToMaxAngle, "MaxAngle");
  vtkSmartPointer<vtkDataArray> edgeRatio =
    quadMeasure(quads, &vtkMeshQuality::SetQuadQualityMeasureToEdgeRatio, "EdgeRatio");
  if (!jacobian || !minAngle || !maxAngle || !edgeRatio)
  {
    vtkErrorMacro(<< "vtkMeshQuality gave no quad measures");
    return 0;
  }
  output->ShallowCopy(quads);
  output->GetCellData()->AddArray(jacobian);
  output->GetCellData()->AddArray(minAngle);
  output->GetCellData()->AddArray(maxAngle);
  output->GetCellData()->AddArray(edgeRatio);
  output->GetCellData()->AddArray(tqm::doubleArray("Bend", s.Bend));
  output->GetPointData()->AddArray(tqm::intArray("Valence", s.Valence));

  double jMin = 1.0, jSum = 0.0, aMin = 360.0, aMax = 0.0, rMax = 1.0;
  int below03 = 0, below0 = 0, above10 = 0;
  for (vtkIdType c = 0; c < jacobian->GetNumberOfTuples(); ++c)
  {
    const double j = jacobian->GetComponent(c, 0);
    jMin = std::min(jMin, j);
    jSum += j;
    below03 += j < 0.3;
    below0 += j < 0.0;
    aMin = std::min(aMin, minAngle->GetComponent(c, 0));
    aMax = std::max(aMax, maxAngle->GetComponent(c, 0));
    // Corners cannot tell a strip from a square: a quad's longest side over its shortest can.
    const double r = edgeRatio->GetComponent(c, 0);
    rMax = std::max(rMax, r);
    above10 += r > 10.0;
  }
  vtkFieldData* fd = output->GetFieldData();
  const double count = std::max<vtkIdType>(1, jacobian->GetNumberOfTuples());
  fd->AddArray(tqm::doubleValue("MinScaledJacobian", jMin));
  fd->AddArray(tqm::doubleValue("MeanScaledJacobian", jSum / count));
  fd->AddArray(tqm::intValue("ScaledJacobianBelow03", below03));
  fd->AddArray(tqm::intValue("ScaledJacobianBelow0", below0));
  fd->AddArray(tqm::doubleValue("MinCornerAngle", aMin));
  fd->AddArray(tqm::doubleValue("MaxCornerAngle", aMax));
  fd->AddArray(tqm::doubleValue("MaxEdgeRatio", rMax));
  fd->AddArray(tqm::intValue("EdgeRatioAbove10", above10));
  fd->AddArray(tqm::doubleValue("MaxBend", s.MaxBend));
  fd->AddArray(tqm::intValue("FoldedOverQuads", s.FoldedOverQuads));
  fd->AddArray(tqm::doubleValue("MeanCornerDeviation", s.MeanCornerDeviation));
  fd->AddArray(tqm::doubleValue("P95CornerDeviation", s.P95CornerDeviation));
  fd->AddArray(tqm::doubleValue("MaxCornerDeviation", s.MaxCornerDeviation));
  fd->AddArray(tqm::intValue("ExtraordinaryVertexCount", s.ExtraordinaryVertices));
  fd->AddArray(tqm::intValue("IrregularBoundaryVertexCount", s.IrregularBoundaryVertices));
  vtkNew<vtkIntArray> histogram;
  histogram->SetName("ValenceHistogram");
  histogram->SetNumberOfComponents(2);
  for (const auto& [v, n] : s.ValenceHistogram)
  {
    const int tuple[2] = { v, n };
    histogram->InsertNextTypedTuple(tuple);
  }
  fd->AddArray(histogram);
  if (measuredAgainstSurface)
  {
    const double diagonal = mesh.boundingBoxDiagonal();
    fd->AddArray(tqm::doubleValue("RelativeHausdorffDistance", s.HausdorffDistance / diagonal));
    if (measuredAgainstFeatures) // (without them a 0 would read as perfect alignment)
    {
      fd->AddArray(
        tqm::doubleValue("RelativeFeatureAlignmentError", s.FeatureAlignmentError / diagonal));
    }
  }
  return 1;
}

void vtkQuadMeshQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SnapTolerance: " << this->SnapTolerance << "\n";
}
