// vtkQuadMeshSmoothing: a thin adapter over tqm::smoothQuadMesh, projecting with
// tqm::SurfaceProjector.
#include "vtkQuadMeshSmoothing.h"

#include "FeatureSet.h"
#include "PolyDataAdapters.h"
#include "QuadMeshSmoothing.h"
#include "SurfaceProjector.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <Eigen/Geometry>

#include <set>

vtkStandardNewMacro(vtkQuadMeshSmoothing);

namespace
{
double distanceToPolyline(const std::vector<Eigen::Vector3d>& line, const Eigen::Vector3d& p)
{
  return (tqm::closestPointOnPolyline(line, p) - p).norm();
}
} // namespace

vtkQuadMeshSmoothing::vtkQuadMeshSmoothing()
{
  this->SetNumberOfInputPorts(3);
}

int vtkQuadMeshSmoothing::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkQuadMeshSmoothing::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* quads = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* featureData = vtkPolyData::GetData(inputVector[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  tqm::SurfaceMesh mesh;
  tqm::FeatureInput input;
  tqm::FeatureSet features;
  tqm::Status st =
    tqm::meshAndFeaturesFromPolyData(surface, featureData, this->SnapTolerance, mesh, input);
  st = st ? tqm::buildFeatureSet(mesh, input, features) : st;
  vtkDataArray* curve = quads ? quads->GetPointData()->GetArray("FeatureCurve") : nullptr;
  vtkDataArray* base = quads ? quads->GetPointData()->GetArray("BaseVertex") : nullptr;
  if (st && (!curve || !base))
  {
    st = tqm::Status::Error(
      "input 0 must be a quad mesh with point data FeatureCurve and BaseVertex (stage 3's output)");
  }
  if (!st)
  {
    vtkErrorMacro(<< st.message());
    return 0;
  }

  // The polylines points slide on: every curve segment's path; boundary points take the nearest
  // boundary segment.
  const std::vector<std::vector<Eigen::Vector3d>> paths = features.paths(mesh.positions());
  std::vector<int> boundarySegments;
  for (int i = 0; i < features.size(); ++i)
  {
    if (features.Features[i].Kind == tqm::FeatureKind::Boundary)
    {
      boundarySegments.push_back(i);
    }
  }
  std::set<std::array<double, 3>> userFixed; // positions of sites and curve ends
  for (const tqm::Feature& f : features.Features)
  {
    for (int v : { f.Vertices.front(), f.Vertices.back() })
    {
      userFixed.insert({ mesh.positions()(v, 0), mesh.positions()(v, 1), mesh.positions()(v, 2) });
    }
  }
  const vtkIdType np = quads->GetNumberOfPoints();
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> cells;
  if (tqm::Status cellsOk = tqm::quadMeshFromPolyData(quads, points, cells); !cellsOk)
  {
    vtkErrorMacro(<< cellsOk.message());
    return 0;
  }
  std::vector<tqm::PointConstraint> constraints(np);
  for (vtkIdType v = 0; v < np; ++v)
  {
    const int c = static_cast<int>(curve->GetComponent(v, 0));
    if (base->GetComponent(v, 0) >= 0)
    {
      // The user's sites and curve ends stay; sites stage 2 inserted are free.
      constraints[v].Kind = userFixed.count({ points[v].x(), points[v].y(), points[v].z() })
        ? tqm::PointConstraint::Fixed
        : tqm::PointConstraint::Free;
    }
    else if (c >= 0 && c < features.size() && features.Features[c].Kind != tqm::FeatureKind::Site)
    {
      constraints[v].Kind = c;
    }
    else if (c == -2 && !boundarySegments.empty())
    {
      int nearest = boundarySegments.front();
      for (int i : boundarySegments)
      {
        nearest =
          distanceToPolyline(paths[i], points[v]) < distanceToPolyline(paths[nearest], points[v])
          ? i
          : nearest;
      }
      constraints[v].Kind = nearest;
    }
  }
  const tqm::SurfaceProjector projector(mesh);
  const tqm::SurfaceProjection project =
    [&projector](const Eigen::Vector3d& p, int& hint, Eigen::Vector3d& normal)
  { return projector.closestPointNear(p, hint, normal); };
  tqm::QuadMeshSmoothingOptions options;
  options.Iterations = this->NumberOfIterations;
  options.Relaxation = this->RelaxationFactor;
  options.Tolerance = this->ConvergenceTolerance;
  options.MaxSurfaceDistance = this->MaxSurfaceDistance * mesh.boundingBoxDiagonal();
  options.RectangleWeight = this->RectangleWeight;
  options.SolveInterval = this->SolveInterval;
  options.UntangleSweeps = this->UntangleSweeps;
  options.PoorQuadJacobian = this->PoorQuadJacobian;
  options.JacobianFloor = this->JacobianFloor;
  const std::vector<Eigen::Vector3d> samples = mesh.vertexPositions();
  tqm::QuadMeshSmoothingReport report;
  st = tqm::smoothQuadMesh(points,
    cells,
    constraints,
    paths,
    project,
    samples,
    options,
    report,
    [this](double progress)
    {
      this->UpdateProgress(progress);
      return !this->GetAbortExecute();
    });
  if (!st)
  {
    vtkErrorMacro(<< st.message());
    return 0;
  }
  output->ShallowCopy(quads);
  vtkNew<vtkPoints> moved;
  moved->SetDataTypeToDouble();
  moved->SetNumberOfPoints(np);
  for (vtkIdType v = 0; v < np; ++v)
  {
    moved->SetPoint(v, points[v].data());
  }
  output->SetPoints(moved);
  output->GetFieldData()->AddArray(tqm::intValue("SmoothingIterations", report.Iterations));
  output->GetFieldData()->AddArray(tqm::intValue("RejectedMoves", report.RejectedMoves));
  output->GetFieldData()->AddArray(tqm::doubleValue("SmoothingMeanMove", report.MeanMove));
  return 1;
}

void vtkQuadMeshSmoothing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "RelaxationFactor: " << this->RelaxationFactor << "\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "MaxSurfaceDistance: " << this->MaxSurfaceDistance << "\n";
  os << indent << "RectangleWeight: " << this->RectangleWeight << "\n";
  os << indent << "SolveInterval: " << this->SolveInterval << "\n";
  os << indent << "UntangleSweeps: " << this->UntangleSweeps << "\n";
  os << indent << "PoorQuadJacobian: " << this->PoorQuadJacobian << "\n";
  os << indent << "JacobianFloor: " << this->JacobianFloor << "\n";
  os << indent << "SnapTolerance: " << this->SnapTolerance << "\n";
}
