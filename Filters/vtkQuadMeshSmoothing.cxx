// vtkQuadMeshSmoothing: a thin adapter over tqm::smoothQuadMesh (and tqm::refineQuadMesh,
// tqm::collapseInvertedQuads), projecting with tqm::SurfaceProjector.
#include "vtkQuadMeshSmoothing.h"

#include "FeatureSet.h"
#include "FoldedQuadCollapse.h"
#include "PolyDataAdapters.h"
#include "QuadCorners.h"
#include "QuadMeshRefinement.h"
#include "QuadMeshSmoothing.h"
#include "QuadSurfaceDistance.h"
#include "SMPParallelFor.h"
#include "SampleThinning.h"
#include "SurfaceProjector.h"
#include "TemplateQuadMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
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
/// At most this many rounds of collapsing the folds left and smoothing again.
constexpr int MaxCollapsePasses = 3;

double distanceToPolyline(const std::vector<Eigen::Vector3d>& line, const Eigen::Vector3d& p)
{
  return (tqm::closestPointOnPolyline(line, p) - p).norm();
}

/// The split mesh, with the coarse one's arrays: its field data, a quad's cell data goes to the
/// quads it splits into, point data is kept at the coarse points and interpolated at the new ones
/// (bilinearly in their coarse quad), but for FeatureCurve (the new points' curve; -2 on a boundary
/// segment) and BaseVertex (-1).
void fillRefinedOutput(vtkPolyData* coarse,
  const tqm::RefinedQuadMesh& refined,
  const tqm::FeatureSet& features,
  vtkPolyData* output)
{
  const vtkIdType np = static_cast<vtkIdType>(refined.Points.size());
  const vtkIdType nq = static_cast<vtkIdType>(refined.Quads.size());
  const vtkIdType coarsePoints = coarse->GetNumberOfPoints();
  const vtkIdType split = nq / std::max<vtkIdType>(1, coarse->GetNumberOfCells());
  output->SetPoints(tqm::pointsOf(refined.Points));
  output->SetPolys(tqm::quadCellsOf(refined.Quads));
  // The counts stage 3 reports hold for the split mesh too: the points it adds are regular.
  output->GetFieldData()->ShallowCopy(coarse->GetFieldData());
  output->GetCellData()->CopyAllocate(coarse->GetCellData(), nq);
  for (vtkIdType q = 0; q < nq; ++q)
  {
    output->GetCellData()->CopyData(coarse->GetCellData(), q / split, q);
  }
  vtkPointData* from = coarse->GetPointData();
  vtkPointData* to = output->GetPointData();
  to->InterpolateAllocate(from, np);
  vtkNew<vtkIdList> corners;
  corners->SetNumberOfIds(4);
  std::vector<int> curve(np), baseVertex(np, -1);
  vtkDataArray* coarseCurve = from->GetArray("FeatureCurve");
  vtkDataArray* coarseBase = from->GetArray("BaseVertex");
  for (vtkIdType v = 0; v < np; ++v)
  {
    if (v < coarsePoints)
    {
      to->CopyData(from, v, v);
      curve[v] = static_cast<int>(coarseCurve->GetComponent(v, 0));
      baseVertex[v] = static_cast<int>(coarseBase->GetComponent(v, 0));
      continue;
    }
    const vtkIdType parent = refined.ParentQuad[v];
    const double u = refined.ParentCoordinates[v].x(), w = refined.ParentCoordinates[v].y();
    double weights[4] = { (1 - u) * (1 - w), u * (1 - w), u * w, (1 - u) * w };
    const vtkIdType* ids;
    vtkIdType count;
    coarse->GetCellPoints(parent, count, ids);
    for (int c = 0; c < 4; ++c)
    {
      corners->SetId(c, ids[c]);
    }
    to->InterpolatePoint(from, v, corners, weights);
    const int kind = refined.Constraints[v].Kind;
    curve[v] =
      kind < 0 ? -1 : (features.Features[kind].Kind == tqm::FeatureKind::Boundary ? -2 : kind);
  }
  to->RemoveArray("FeatureCurve");
  to->RemoveArray("BaseVertex");
  to->AddArray(tqm::intArray("FeatureCurve", curve));
  to->AddArray(tqm::intArray("BaseVertex", baseVertex));
}

/// The output once folds were collapsed: the mesh's points and quads, each with the arrays of the
/// point or quad of `output` it came from.
void keepCollapsedOutput(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<int>& pointOrigin,
  const std::vector<int>& quadOrigin,
  vtkPolyData* output)
{
  vtkNew<vtkPolyData> kept;
  kept->SetPoints(tqm::pointsOf(points));
  kept->SetPolys(tqm::quadCellsOf(quads));
  // Stage 3's counts, but for its extraordinary points: the collapses add some.
  kept->GetFieldData()->ShallowCopy(output->GetFieldData());
  kept->GetFieldData()->RemoveArray("ExtraordinaryVertexCount");
  kept->GetFieldData()->AddArray(
    tqm::intValue("ExtraordinaryVertexCount", tqm::extraordinaryPointCount(points.size(), quads)));
  kept->GetPointData()->CopyAllocate(output->GetPointData(), pointOrigin.size());
  for (size_t v = 0; v < pointOrigin.size(); ++v)
  {
    kept->GetPointData()->CopyData(output->GetPointData(), pointOrigin[v], v);
  }
  kept->GetCellData()->CopyAllocate(output->GetCellData(), quadOrigin.size());
  for (size_t q = 0; q < quadOrigin.size(); ++q)
  {
    kept->GetCellData()->CopyData(output->GetCellData(), quadOrigin[q], q);
  }
  output->ShallowCopy(kept);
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
  vtkPolyData* featureData = vtkPolyData::GetData(inputVector[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  vtkSmartPointer<vtkPolyData> surface; // polygons and strips split into triangles
  tqm::TriangulatedCells surfaceCells;
  tqm::SurfaceMesh mesh;
  tqm::FeatureInput input;
  tqm::FeatureSet features;
  tqm::Status st =
    tqm::triangulatedSurface(vtkPolyData::GetData(inputVector[1]), surface, surfaceCells);
  st = st ? tqm::meshAndFeaturesFromPolyData(surface, featureData, this->SnapTolerance, mesh, input)
          : st;
  st = st ? tqm::buildFeatureSet(mesh, input, features) : st;
  vtkDataArray* curve = quads ? quads->GetPointData()->GetArray("FeatureCurve") : nullptr;
  vtkDataArray* base = quads ? quads->GetPointData()->GetArray("BaseVertex") : nullptr;
  if (st && (!curve || !base))
  {
    st = tqm::Status::Error(
      "input 0 must be a quad mesh with point data FeatureCurve and BaseVertex (stage 3's output)");
  }
  st = st ? tqm::checkValueCount(
              curve, quads->GetNumberOfPoints(), "input 0's point data FeatureCurve", "points")
          : st;
  st = st ? tqm::checkValueCount(
              base, quads->GetNumberOfPoints(), "input 0's point data BaseVertex", "points")
          : st;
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
  options.SizeCompensation = this->SizeCompensation;
  options.SolveInterval = this->SolveInterval;
  options.UntangleSweeps = this->UntangleSweeps;
  options.CornerSweeps = this->CornerSweeps;
  options.FoldRepairSweeps = this->FoldRepairSweeps;
  options.PoorQuadJacobian = this->PoorQuadJacobian;
  options.JacobianFloor = this->JacobianFloor;
  options.MinEdgeRatio = this->MinEdgeRatio;
  options.Parallel = tqm::smpParallelFor(this->NumberOfThreads);
  const std::vector<Eigen::Vector3d> samples = mesh.vertexPositions();
  const int k = this->CoarseToFineSplit;
  // Unfolding the coarse mesh of a split would unfold quads k times too large, in ways the split
  // mesh's sweeps then cannot undo (rocker-arm-sharp at resolution 32: an inverted quad).
  options.UnfoldSweeps = k > 1 ? 0 : this->UnfoldSweeps;
  // Coarse to fine: the input's points take about 1 / k^2 of the work (they are that share of
  // the output's), the split mesh's the rest.
  const double coarseShare = k > 1 ? 0.25 : 1.0;
  // Before a split, coarse quads with more than ThinnedFrom input vertices each (a dense input)
  // are held to one vertex per cell half a coarse edge wide (SampleThinning.h); the split ones to
  // every vertex.
  constexpr size_t ThinnedFrom = 8;
  const bool thin = k > 1 && !cells.empty() && samples.size() > ThinnedFrom * cells.size();
  const std::vector<Eigen::Vector3d> thinned = thin
    ? tqm::onePerCell(samples, 0.5 * tqm::meanEdgeLength(points, cells))
    : std::vector<Eigen::Vector3d>();
  const auto smooth = [&](std::vector<Eigen::Vector3d>& at,
                        const std::vector<std::array<int, 4>>& quadsOf,
                        const std::vector<tqm::PointConstraint>& constraintsOf,
                        const std::vector<Eigen::Vector3d>& samplesOf,
                        double progressStart,
                        double progressLength,
                        tqm::QuadMeshSmoothingReport& report)
  {
    return tqm::smoothQuadMesh(at,
      quadsOf,
      constraintsOf,
      paths,
      project,
      samplesOf,
      options,
      report,
      [this, progressStart, progressLength](double progress)
      {
        this->UpdateProgress(progressStart + progressLength * progress);
        return !this->GetAbortExecute();
      });
  };
  tqm::QuadMeshSmoothingReport coarseReport, report;
  st = smooth(points,
    cells,
    constraints,
    thin ? thinned : samples,
    0.0,
    coarseShare,
    k > 1 ? coarseReport : report);
  tqm::RefinedQuadMesh refined;
  if (st && k > 1)
  {
    st = tqm::refineQuadMesh(points, cells, constraints, paths, project, k, refined);
    options.Iterations = this->SplitIterations;
    options.CornerSweeps = this->SplitCornerSweeps;
    options.UnfoldSweeps = this->UnfoldSweeps;
    st = st ? smooth(refined.Points,
                refined.Quads,
                refined.Constraints,
                samples,
                coarseShare,
                1.0 - coarseShare,
                report)
            : st;
  }
  tqm::CollapsedQuadMesh last;
  if (st && this->CollapseFolds)
  {
    options.Iterations = 0; // the passes after a collapse
    st = tqm::collapseFoldsAndSmooth(
      k > 1 ? refined.Points : points,
      k > 1 ? refined.Quads : cells,
      k > 1 ? refined.Constraints : constraints,
      project,
      [&](tqm::CollapsedQuadMesh& mesh)
      {
        tqm::QuadMeshSmoothingReport again;
        return smooth(mesh.Points, mesh.Quads, mesh.Constraints, samples, 1.0, 0.0, again);
      },
      MaxCollapsePasses,
      last);
  }
  const int collapsed = last.Collapsed;
  if (!st)
  {
    vtkErrorMacro(<< st.message());
    return 0;
  }
  if (k > 1)
  {
    fillRefinedOutput(quads, refined, features, output);
    output->GetFieldData()->AddArray(
      tqm::intValue("CoarseSmoothingIterations", coarseReport.Iterations));
    output->GetFieldData()->AddArray(
      tqm::intValue("CoarseCornerSweeps", coarseReport.CornerSweeps));
  }
  else
  {
    output->ShallowCopy(quads);
    output->SetPoints(tqm::pointsOf(points));
  }
  // What the result is judged by: its folds, and after a split the surface samples farther from
  // the quads than the limit (a coarse mesh can miss thin parts that the split one cannot reach).
  const std::vector<Eigen::Vector3d>& finalPoints =
    collapsed > 0 ? last.Points : (k > 1 ? refined.Points : points);
  const std::vector<std::array<int, 4>>& finalQuads =
    collapsed > 0 ? last.Quads : (k > 1 ? refined.Quads : cells);
  if (k > 1 && options.MaxSurfaceDistance > 0.0)
  {
    std::vector<int> nearest;
    std::vector<double> distance;
    int uncovered = 0;
    if (tqm::nearestQuads(finalPoints, finalQuads, samples, nearest, &distance, options.Parallel))
    {
      uncovered = static_cast<int>(std::count_if(distance.begin(),
        distance.end(),
        [&](double d) { return d > options.MaxSurfaceDistance * (1.0 + 1e-9); }));
    }
    output->GetFieldData()->AddArray(tqm::intValue("UncoveredSamples", uncovered));
  }
  output->GetFieldData()->AddArray(
    tqm::intValue("InvertedQuads", tqm::invertedQuadCount(finalPoints, finalQuads)));
  if (collapsed > 0)
  {
    keepCollapsedOutput(last.Points, last.Quads, last.PointOrigin, last.QuadOrigin, output);
  }
  output->GetFieldData()->AddArray(tqm::intValue("CollapsedFolds", collapsed));
  output->GetFieldData()->AddArray(tqm::intValue("TurnedEdges", collapsed > 0 ? last.Turned : 0));
  output->GetFieldData()->AddArray(tqm::intValue("CoarseToFineSplit", k));
  output->GetFieldData()->AddArray(tqm::intValue("SmoothingIterations", report.Iterations));
  output->GetFieldData()->AddArray(tqm::intValue("RejectedMoves", report.RejectedMoves));
  output->GetFieldData()->AddArray(tqm::intValue("CornerSweeps", report.CornerSweeps));
  output->GetFieldData()->AddArray(tqm::doubleValue("SmoothingMeanMove", report.MeanMove));
  return 1;
}

namespace
{
/// A count in the field data of a smoothing's output (0 without it).
double countOf(vtkPolyData* output, const char* name)
{
  vtkDataArray* a = output->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : 0.0;
}
} // namespace

bool vtkQuadMeshSmoothing::SplitFellShort(vtkPolyData* output)
{
  return countOf(output, "CoarseToFineSplit") > 1 &&
    (countOf(output, "InvertedQuads") > 0 || countOf(output, "UncoveredSamples") > 0);
}

bool vtkQuadMeshSmoothing::WholeIsBetter(vtkPolyData* split, vtkPolyData* whole)
{
  const double before = countOf(split, "InvertedQuads"), after = countOf(whole, "InvertedQuads");
  return after < before || (after == before && countOf(split, "UncoveredSamples") > 0);
}

void vtkQuadMeshSmoothing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "RelaxationFactor: " << this->RelaxationFactor << "\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "MaxSurfaceDistance: " << this->MaxSurfaceDistance << "\n";
  os << indent << "RectangleWeight: " << this->RectangleWeight << "\n";
  os << indent << "SizeCompensation: " << this->SizeCompensation << "\n";
  os << indent << "SolveInterval: " << this->SolveInterval << "\n";
  os << indent << "UntangleSweeps: " << this->UntangleSweeps << "\n";
  os << indent << "CornerSweeps: " << this->CornerSweeps << "\n";
  os << indent << "FoldRepairSweeps: " << this->FoldRepairSweeps << "\n";
  os << indent << "UnfoldSweeps: " << this->UnfoldSweeps << "\n";
  os << indent << "PoorQuadJacobian: " << this->PoorQuadJacobian << "\n";
  os << indent << "JacobianFloor: " << this->JacobianFloor << "\n";
  os << indent << "MinEdgeRatio: " << this->MinEdgeRatio << "\n";
  os << indent << "CoarseToFineSplit: " << this->CoarseToFineSplit << "\n";
  os << indent << "SplitIterations: " << this->SplitIterations << "\n";
  os << indent << "SplitCornerSweeps: " << this->SplitCornerSweeps << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "CollapseFolds: " << (this->CollapseFolds ? "On" : "Off") << "\n";
  os << indent << "SnapTolerance: " << this->SnapTolerance << "\n";
}
