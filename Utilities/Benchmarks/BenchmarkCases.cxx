#include "BenchmarkCases.h"

#include "MeshIO.h"
#include "PolyDataAdapters.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLoopSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cstdlib>
#include <limits>
#include <map>
#include <sys/stat.h>

namespace tqm::benchmarks
{

vtkPolyData* sharedMesh(const std::string& name, int subdivisions)
{
  static std::map<std::pair<std::string, int>, vtkSmartPointer<vtkPolyData>> cache;
  auto& mesh = cache[{ name, subdivisions }];
  if (!mesh)
  {
    const std::string path = std::string(TQM_SHARED_DATA_DIR) + "/meshes/" + name;
    struct stat info;
    if (::stat(path.c_str(), &info) != 0)
    {
      return nullptr;
    }
    std::string error;
    mesh = tqmesh::readMesh(path, error);
    if (mesh && subdivisions > 0)
    {
      vtkNew<vtkLoopSubdivisionFilter> loop;
      loop->SetInputData(mesh);
      loop->SetNumberOfSubdivisions(subdivisions);
      loop->Update();
      mesh = loop->GetOutput();
    }
  }
  return mesh;
}

int filterThreads()
{
  const char* backend = std::getenv("VTK_SMP_BACKEND_IN_USE");
  return backend && *backend ? 0 : 1;
}

vtkSmartPointer<vtkPolyData> farthestSites(vtkPolyData* mesh, int count)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("MeshVertexId");
  vtkIdType next = 0;
  for (int s = 0; s < count; ++s)
  {
    double p[3], q[3];
    mesh->GetPoint(next, p);
    const vtkIdType id = points->InsertNextPoint(p);
    verts->InsertNextCell(1, &id);
    ids->InsertNextValue(next);
    vtkIdType farthest = 0;
    for (vtkIdType v = 0; v < n; ++v)
    {
      mesh->GetPoint(v, q);
      const double d = (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
        (q[2] - p[2]) * (q[2] - p[2]);
      distance[v] = std::min(distance[v], d);
      farthest = distance[v] > distance[farthest] ? v : farthest;
    }
    next = farthest;
  }
  auto features = vtkSmartPointer<vtkPolyData>::New();
  features->SetPoints(points);
  features->SetVerts(verts);
  features->GetPointData()->AddArray(ids);
  return features;
}

bool sharedInput(benchmark::State& state,
  const char* name,
  int subdivisions,
  const char* features,
  vtkPolyData*& mesh,
  vtkSmartPointer<vtkPolyData>& featureData)
{
  mesh = sharedMesh(name, subdivisions);
  std::string error;
  featureData = !mesh ? nullptr
    : features
    ? tqmesh::readFeatures(std::string(TQM_SHARED_DATA_DIR) + "/features/" + features, mesh, error)
    : farthestSites(mesh);
  if (!featureData)
  {
    state.SkipWithError("../shared/data is not here");
    return false;
  }
  return true;
}

bool setUp(benchmark::State& state, const char* name, int subdivisions, CoreCase& c, int sites)
{
  c.Mesh = sharedMesh(name, subdivisions);
  if (!c.Mesh)
  {
    state.SkipWithError("../shared/data is not here");
    return false;
  }
  if (!tqm::surfaceMeshFromPolyData(c.Mesh, c.Surface) ||
    !tqm::featureInputFromPolyData(
      farthestSites(c.Mesh, sites), c.Mesh, c.Surface, 0.01, c.Input) ||
    !tqm::buildFeatureSet(c.Surface, c.Input, c.Features))
  {
    state.SkipWithError("could not set up the features");
    return false;
  }
  return true;
}

} // namespace tqm::benchmarks
