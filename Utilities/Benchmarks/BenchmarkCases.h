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

/// The filters' NumberOfThreads: 1, since the goals are on one core, unless VTK_SMP_BACKEND_IN_USE
/// names a backend: then 0, its threads (VTK_SMP_MAX_THREADS sets how many).
int filterThreads();

/// `count` sites by farthest-point sampling (Euclidean, from vertex 0), as a feature polydata.
vtkSmartPointer<vtkPolyData> farthestSites(vtkPolyData* mesh, int count = 80);

/// The input of a benchmark of whole stages: sharedMesh(name, subdivisions) with the feature file
/// `features` of ../shared/data/features, or with 80 farthest sites when `features` is null.
/// Skips the benchmark (SkipWithError) and returns false when the shared data is not here.
bool sharedInput(benchmark::State& state,
  const char* name,
  int subdivisions,
  const char* features,
  vtkPolyData*& mesh,
  vtkSmartPointer<vtkPolyData>& featureData);

/// A benchmark of whole stages: `Run(state, mesh, features, resolution)` on sharedInput(...).
template<void (*Run)(benchmark::State&, vtkPolyData*, vtkPolyData*, int)>
void onSharedInput(benchmark::State& state,
  const char* name,
  int subdivisions,
  const char* features,
  int resolution)
{
  vtkPolyData* mesh = nullptr;
  vtkSmartPointer<vtkPolyData> featureData;
  if (sharedInput(state, name, subdivisions, features, mesh, featureData))
  {
    Run(state, mesh, featureData, resolution);
  }
}

/// Registers `function` (an onSharedInput<...>) on the cases the pipeline and stage-4 benchmarks
/// share: armadillo with 80 farthest sites at the automatic resolution and at 6, fandisk with its
/// creases, and fertility Loop-subdivided 3 times (288K vertices; one iteration).
#define TQM_BENCHMARK_SHARED_INPUTS(function)                                                      \
  BENCHMARK_CAPTURE(function, armadillo_26K_80sites, "armadillo.off", 0, nullptr, 0)               \
    ->Unit(benchmark::kMillisecond);                                                               \
  BENCHMARK_CAPTURE(function, armadillo_26K_80sites_resolution6, "armadillo.off", 0, nullptr, 6)   \
    ->Unit(benchmark::kMillisecond);                                                               \
  BENCHMARK_CAPTURE(function, fandisk_6K_sharp40, "fandisk.off", 0, "fandisk-sharp40.json", 0)     \
    ->Unit(benchmark::kMillisecond);                                                               \
  BENCHMARK_CAPTURE(function, fertility_loop3_288K_80sites, "fertility.off", 3, nullptr, 0)        \
    ->Unit(benchmark::kMillisecond)                                                                \
    ->Iterations(1)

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
