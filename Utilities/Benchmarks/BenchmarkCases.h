// The inputs the benchmarks share: meshes from ../shared/data (optionally Loop-subdivided) with
// sites placed by farthest-point sampling.
#ifndef tqm_BenchmarkCases_h
#define tqm_BenchmarkCases_h

#include "FeatureSet.h"
#include "SurfaceMesh.h"

#include <vtkSmartPointer.h>

#include <benchmark/benchmark.h>

class vtkPolyData;

namespace tqm::benchmarks
{

/// A mesh from ../shared/data/meshes, Loop-subdivided `subdivisions` times; cached. Null when
/// absent.
vtkPolyData* sharedMesh(const std::string& name, int subdivisions);

/// A feature file from ../shared/data/features for `mesh`. Null when absent or unreadable.
vtkSmartPointer<vtkPolyData> sharedFeatures(const std::string& name, vtkPolyData* mesh);

/// `count` sites by farthest-point sampling (Euclidean, from vertex 0), as a feature polydata.
vtkSmartPointer<vtkPolyData> farthestSites(vtkPolyData* mesh, int count = 80);

/// A shared mesh with its farthest-point sites, resolved for the core algorithms.
struct CoreCase
{
  vtkPolyData* Mesh = nullptr;
  SurfaceMesh Surface;
  FeatureInput Input;
  FeatureSet Features;
};

/// Fills `c`; skips the benchmark (SkipWithError) and returns false when that is not possible.
bool setUp(benchmark::State& state,
  const char* name,
  int subdivisions,
  CoreCase& c,
  int sites = 80);

} // namespace tqm::benchmarks

#endif
