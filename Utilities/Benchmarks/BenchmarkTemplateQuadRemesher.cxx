// The whole pipeline (vtkTemplateQuadRemesher: stages 1-4, its defaults) on shared meshes with 80
// farthest-point sites, at the automatic resolution (about half the input's vertices in quads), and
// armadillo also at resolution 6, the goal's ~5K quads; and on a CAD model with its shared crease
// curves (whose base triangulation gets edge flips); the 288K case (resolution 32) is laid coarse
// to fine by default (templates at a quarter of the resolution, stage 4 splitting every quad into
// 4 x 4), and single-level too for comparison:
//
//   build/Utilities/Benchmarks/BenchmarkTemplateQuadRemesher --benchmark_repetitions=3
//
// Goal (issue 5): 25K input vertices, ~80 features, ~5K quads under 0.5 s; ~250K under 5 s.
// Counters: quads. Needs ../shared/data; skips without it.
#include "BenchmarkCases.h"
#include "vtkTemplateQuadRemesher.h"

#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

namespace
{
using namespace tqm::benchmarks;

/// Remeshes `mesh` with `features` at `resolution` (0: automatic), coarse to fine by Split (0:
/// automatic).
template<int Split>
void run(benchmark::State& state, vtkPolyData* mesh, vtkPolyData* features, int resolution)
{
  vtkNew<vtkTemplateQuadRemesher> remesher;
  remesher->SetInputData(0, mesh);
  remesher->SetFeaturesData(features);
  remesher->SetResolution(resolution);
  remesher->SetCoarseToFineSplit(Split);
  remesher->SetNumberOfThreads(filterThreads());
  for (auto _ : state)
  {
    remesher->Modified();
    if (remesher->GetExecutive()->Update() != 1)
    {
      state.SkipWithError("the remesher failed");
      return;
    }
  }
  state.counters["quads"] = static_cast<double>(remesher->GetOutput()->GetNumberOfCells());
  state.counters["input_vertices"] = static_cast<double>(mesh->GetNumberOfPoints());
}

/// `name` with the feature file `features` (or 80 farthest sites when null) at `resolution`.
const auto Remesh = onSharedInput<run<0>>;
const auto RemeshSingleLevel = onSharedInput<run<1>>;
} // namespace

TQM_BENCHMARK_SHARED_INPUTS(Remesh);
BENCHMARK_CAPTURE(RemeshSingleLevel, fertility_loop3_288K_80sites, "fertility.off", 3, nullptr, 0)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(1);

BENCHMARK_MAIN();
