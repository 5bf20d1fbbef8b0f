#include "PolyDataAdapters.h"

#include "CurveJunctions.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tqm
{

namespace
{
/// The corners of a polygon with each one that repeats the one before (cyclically) taken out.
void distinctCorners(vtkIdType n, const vtkIdType* ids, std::vector<vtkIdType>& corners)
{
  corners.clear();
  for (vtkIdType k = 0; k < n; ++k)
  {
    if (ids[k] != ids[(k + n - 1) % n])
    {
      corners.push_back(ids[k]);
    }
  }
  if (corners.empty() && n > 0)
  {
    corners.push_back(ids[0]); // every corner the same point
  }
}
} // namespace

std::string TriangulatedCells::droppedNote() const
{
  return this->Dropped > 0 ? "left out " + std::to_string(this->Dropped) +
      " polygons of the input with fewer than three distinct corners (no area)"
                           : std::string();
}

Status triangulatedSurface(vtkPolyData* input,
  vtkSmartPointer<vtkPolyData>& surface,
  TriangulatedCells& cells)
{
  surface = input;
  cells = TriangulatedCells();
  if (!input || input->GetNumberOfVerts() + input->GetNumberOfLines() > 0)
  {
    return Status();
  }
  vtkCellArray* polys = input->GetPolys();
  auto polygon = vtk::TakeSmartPointer(polys->NewIterator());
  std::vector<vtkIdType> corners;
  for (polygon->GoToFirstCell(); !polygon->IsDoneWithTraversal(); polygon->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    polygon->GetCurrentCell(n, ids);
    if (n < 3)
    {
      cells = TriangulatedCells(); // nothing changed: surfaceMeshFromPolyData names this cell
      return Status();
    }
    distinctCorners(n, ids, corners);
    const auto distinct = static_cast<vtkIdType>(corners.size());
    cells.Dropped += distinct < 3;
    cells.Split += distinct > 3;
    // (a, b, b, c) is changed too: it becomes (a, b, c).
    cells.Split += distinct == 3 && n > 3;
  }
  cells.Split += input->GetNumberOfStrips();
  if (cells.Split + cells.Dropped == 0)
  {
    return Status();
  }
  vtkPoints* points = input->GetPoints();
  vtkCellData* cellData = input->GetCellData();
  auto triangulated = vtkSmartPointer<vtkPolyData>::New();
  triangulated->SetPoints(points);
  triangulated->GetPointData()->PassData(input->GetPointData());
  triangulated->GetFieldData()->PassData(input->GetFieldData());
  triangulated->GetCellData()->CopyAllocate(cellData);
  vtkNew<vtkCellArray> triangles;
  // Triangle a, b, c of cell `cell` (polygons first, then strips, as vtkPolyData numbers them).
  const auto add = [&](vtkIdType cell, vtkIdType a, vtkIdType b, vtkIdType c)
  {
    const vtkIdType corner[3] = { a, b, c };
    triangulated->GetCellData()->CopyData(cellData, cell, triangles->InsertNextCell(3, corner));
  };
  vtkNew<vtkPolygon> shape;
  vtkNew<vtkIdList> pieces;
  vtkIdType cell = 0;
  for (polygon->GoToFirstCell(); !polygon->IsDoneWithTraversal(); polygon->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    polygon->GetCurrentCell(n, ids);
    distinctCorners(n, ids, corners);
    const auto distinct = static_cast<vtkIdType>(corners.size());
    if (distinct < 3)
    {
      continue;
    }
    if (distinct == 3)
    {
      add(cell, corners[0], corners[1], corners[2]);
      continue;
    }
    shape->Initialize(static_cast<int>(distinct), corners.data(), points);
    if (!shape->Triangulate(pieces) || pieces->GetNumberOfIds() != 3 * (distinct - 2))
    {
      std::ostringstream msg;
      msg << "cell " << cell << " of the input mesh, a polygon with " << n
          << " points, cannot be split into triangles (it crosses itself or is degenerate)";
      return Status::Error(msg.str());
    }
    // Triangulate() numbers the polygon's corners 0..distinct-1.
    for (vtkIdType k = 0; k < pieces->GetNumberOfIds(); k += 3)
    {
      add(cell,
        corners[pieces->GetId(k)],
        corners[pieces->GetId(k + 1)],
        corners[pieces->GetId(k + 2)]);
    }
  }
  auto strip = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
  for (strip->GoToFirstCell(); !strip->IsDoneWithTraversal(); strip->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    strip->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      // Every other triangle of a strip turns the other way round; a repeated point is a turn of
      // the strip, no triangle of the surface.
      const vtkIdType a = ids[k + (k % 2)], b = ids[k + 1 - (k % 2)], c = ids[k + 2];
      if (a != b && b != c && a != c)
      {
        add(cell, a, b, c);
      }
    }
  }
  triangulated->SetPolys(triangles);
  surface = triangulated;
  return Status();
}

Status surfaceMeshFromPolyData(vtkPolyData* input, SurfaceMesh& mesh)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return Status::Error("the input mesh is empty");
  }
  const vtkIdType others =
    input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips();
  if (others > 0)
  {
    std::ostringstream msg;
    msg << "the input mesh has " << input->GetNumberOfVerts() << " vertex, "
        << input->GetNumberOfLines() << " line and " << input->GetNumberOfStrips()
        << " triangle-strip cells; a surface is polygons only";
    return Status::Error(msg.str());
  }
  const vtkIdType nv = input->GetNumberOfPoints();
  Eigen::MatrixX3d V(nv, 3);
  for (vtkIdType i = 0; i < nv; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    V.row(i) << p[0], p[1], p[2];
  }
  vtkCellArray* polys = input->GetPolys();
  Eigen::MatrixX3i F(polys->GetNumberOfCells(), 3);
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType f = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++f)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 3)
    {
      std::ostringstream msg;
      msg << "cell " << f << " of the input mesh is a polygon with " << n
          << " points, not a triangle";
      return Status::Error(msg.str());
    }
    F.row(f) << static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]);
  }
  SurfaceMesh built;
  Status st = SurfaceMesh::build(V, F, built); // checks the coordinates are finite first
  st = st ? SurfaceMesh::checkDistinctPositions(V) : st;
  st = st ? built.checkManifoldVertices() : st;
  if (st)
  {
    mesh = std::move(built);
  }
  return st;
}

namespace
{
/// Resolves feature points to mesh vertices, building the cell locator only when a point needs it.
class FeatureSnapper
{
public:
  FeatureSnapper(vtkPolyData* features,
    vtkPolyData* surface,
    const SurfaceMesh& mesh,
    double tolerance)
    : Features(features)
    , Surface(surface)
    , Mesh(mesh)
    , Tolerance(tolerance * mesh.boundingBoxDiagonal())
  {
    this->Ids = features->GetPointData()->GetArray("MeshVertexId");
  }

  Status vertexOf(vtkIdType point, const std::string& name, int& vertex)
  {
    if (point < 0 || point >= this->Features->GetNumberOfPoints())
    {
      return Status::Error(name + ": the cell refers to point " + std::to_string(point) +
        ", but the features have " + std::to_string(this->Features->GetNumberOfPoints()));
    }
    if (this->Ids)
    {
      const double id = this->Ids->GetComponent(point, 0);
      if (id >= 0)
      {
        if (id != std::floor(id) || id >= this->Mesh.vertexCount())
        {
          std::ostringstream msg;
          msg << name << ": MeshVertexId " << id << " is not a vertex id of the mesh (it has "
              << this->Mesh.vertexCount() << " vertices)";
          return Status::Error(msg.str());
        }
        vertex = static_cast<int>(id);
        return Status();
      }
    }
    if (!this->Locator)
    {
      this->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
      this->Locator->SetDataSet(this->Surface);
      this->Locator->BuildLocator();
    }
    double p[3], closest[3], distance2;
    this->Features->GetPoint(point, p);
    vtkIdType cell;
    int subId;
    this->Locator->FindClosestPoint(p, closest, this->Cell, cell, subId, distance2);
    const double distance = std::sqrt(distance2);
    if (cell < 0 || !(distance <= this->Tolerance))
    {
      std::ostringstream msg;
      msg << name << ": point (" << p[0] << ", " << p[1] << ", " << p[2] << ") is " << distance
          << " from the mesh, more than the tolerance " << this->Tolerance;
      return Status::Error(msg.str());
    }
    double best = -1.0;
    for (int c = 0; c < 3; ++c)
    {
      const int v = this->Mesh.faces()(cell, c);
      const double d =
        (this->Mesh.positions().row(v) - Eigen::RowVector3d(p[0], p[1], p[2])).squaredNorm();
      if (best < 0.0 || d < best)
      {
        best = d;
        vertex = v;
      }
    }
    return Status();
  }

private:
  vtkPolyData* Features;
  vtkPolyData* Surface;
  const SurfaceMesh& Mesh;
  double Tolerance;
  vtkDataArray* Ids = nullptr;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  vtkNew<vtkGenericCell> Cell;
};

/// A named one-component array of type Array holding `values`.
template<class Array, class T>
vtkSmartPointer<Array> namedArray(const char* name, const std::vector<T>& values)
{
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}
} // namespace

Status featureInputFromPolyData(vtkPolyData* features,
  vtkPolyData* surface,
  const SurfaceMesh& mesh,
  double tolerance,
  FeatureInput& input)
{
  input = FeatureInput();
  if (!features)
  {
    return Status::Error("no feature input");
  }
  if (vtkDataArray* ids = features->GetPointData()->GetArray("MeshVertexId"))
  {
    if (Status st = checkValueCount(
          ids, features->GetNumberOfPoints(), "the features' point data MeshVertexId", "points");
        !st)
    {
      return st;
    }
  }
  FeatureSnapper snapper(features, surface, mesh, tolerance);
  vtkIdType n;
  const vtkIdType* ids;
  auto verts = vtk::TakeSmartPointer(features->GetVerts()->NewIterator());
  for (verts->GoToFirstCell(); !verts->IsDoneWithTraversal(); verts->GoToNextCell())
  {
    verts->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      int v;
      if (Status st = snapper.vertexOf(ids[k], "site " + std::to_string(input.Sites.size()), v);
          !st)
      {
        return st;
      }
      input.Sites.push_back(v);
    }
  }
  auto lines = vtk::TakeSmartPointer(features->GetLines()->NewIterator());
  for (lines->GoToFirstCell(); !lines->IsDoneWithTraversal(); lines->GoToNextCell())
  {
    lines->GetCurrentCell(n, ids);
    const std::string name = "curve " + std::to_string(input.Curves.size());
    std::vector<int> curve;
    for (vtkIdType k = 0; k < n; ++k)
    {
      int v;
      if (Status st = snapper.vertexOf(ids[k], name + ", point " + std::to_string(k), v); !st)
      {
        return st;
      }
      curve.push_back(v);
    }
    input.Curves.push_back(std::move(curve));
  }
  // Every filter reads its features through here, so all of them see the same joined curves (the
  // feature numbers of T's edges and of stage 4's curves agree).
  joinCurveEnds(mesh, input, input.Notes);
  return Status();
}

vtkSmartPointer<vtkIntArray> intArray(const char* name, const std::vector<int>& values)
{
  return namedArray<vtkIntArray>(name, values);
}

vtkSmartPointer<vtkIntArray> intValue(const char* name, int value)
{
  return intArray(name, std::vector<int>{ value });
}

vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, const std::vector<double>& values)
{
  return namedArray<vtkDoubleArray>(name, values);
}

vtkSmartPointer<vtkDoubleArray> doubleValue(const char* name, double value)
{
  return doubleArray(name, std::vector<double>{ value });
}

Status meshAndFeaturesFromPolyData(vtkPolyData* surface,
  vtkPolyData* features,
  double tolerance,
  SurfaceMesh& mesh,
  FeatureInput& input)
{
  if (Status st = surfaceMeshFromPolyData(surface, mesh); !st)
  {
    return st;
  }
  if (Status st = featureInputFromPolyData(features, surface, mesh, tolerance, input); !st)
  {
    return Status::Error("invalid features: " + st.message());
  }
  return Status();
}

Status checkValueCount(vtkDataArray* array,
  vtkIdType count,
  const std::string& what,
  const char* elements)
{
  if (array->GetNumberOfTuples() == count)
  {
    return Status();
  }
  return Status::Error(what + " has " + std::to_string(array->GetNumberOfTuples()) +
    " values for " + std::to_string(count) + " " + elements);
}

Status quadMeshFromPolyData(vtkPolyData* polyData,
  std::vector<Eigen::Vector3d>& points,
  std::vector<std::array<int, 4>>& quads)
{
  points.resize(polyData->GetNumberOfPoints());
  for (vtkIdType v = 0; v < polyData->GetNumberOfPoints(); ++v)
  {
    points[v] = Eigen::Vector3d(polyData->GetPoint(v));
  }
  quads.clear();
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < polyData->GetNumberOfCells(); ++c)
  {
    polyData->GetCellPoints(c, npts, pts);
    if (npts != 4)
    {
      return Status::Error("cell " + std::to_string(c) + " of the quad mesh has " +
        std::to_string(npts) + " points, not 4");
    }
    quads.push_back({ static_cast<int>(pts[0]),
      static_cast<int>(pts[1]),
      static_cast<int>(pts[2]),
      static_cast<int>(pts[3]) });
  }
  return Status();
}

vtkSmartPointer<vtkPoints> pointsOf(const std::vector<Eigen::Vector3d>& points)
{
  auto result = vtkSmartPointer<vtkPoints>::New();
  result->SetDataTypeToDouble();
  result->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t v = 0; v < points.size(); ++v)
  {
    result->SetPoint(static_cast<vtkIdType>(v), points[v].data());
  }
  return result;
}

vtkSmartPointer<vtkCellArray> quadCellsOf(const std::vector<std::array<int, 4>>& quads)
{
  auto result = vtkSmartPointer<vtkCellArray>::New();
  result->AllocateExact(
    static_cast<vtkIdType>(quads.size()), 4 * static_cast<vtkIdType>(quads.size()));
  for (const auto& q : quads)
  {
    const vtkIdType ids[4] = { q[0], q[1], q[2], q[3] };
    result->InsertNextCell(4, ids);
  }
  return result;
}

} // namespace tqm
