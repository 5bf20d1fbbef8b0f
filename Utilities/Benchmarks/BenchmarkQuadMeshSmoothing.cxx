// Stage 4 alone (vtkQuadMeshSmoothing, default settings) on the quad meshes stages 1-3 make, run
// once before timing: armadillo with 80 farthest-point sites at the automatic resolution and at
// resolution 6 (the goal's ~5K quads), fandisk with its shared crease curves, and fertility
// Loop-subdivided 3 times (288K vertices, 140K quads), where stage 4 is half of the pipeline's
// time:
//
//   build/Utilities/Benchmarks/BenchmarkQuadMeshSmoothing --benchmark_repetitions=3
//
// Counters: quads, sweeps. Needs ../shared/data; skips without it.
#include "BenchmarkCases.h"
#include "QuadTemplates.h"
#include "vtkBaseTriangulation.h"
#include "vtkQuadMeshSmoothing.h"
#include "vtkQuadTemplateArrangement.h"

#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

namespace
{
using namespace tqm::benchmarks;

/// Smooths the quad mesh of `mesh` with `features` at `resolution` (0: automatic).
void run(benchmark::State& state, vtkPolyData* mesh, vtkPolyData* features, int resolution)
{
  vtkNew<vtkBaseTriangulation> base;
  base->SetInputData(0, mesh);
  base->SetFeaturesData(features);
  base->SetNumberOfThreads(filterThreads());
  if (base->GetExecutive()->Update() != 1)
  {
    state.SkipWithError("stage 2 failed");
    return;
  }
  vtkNew<vtkQuadTemplateArrangement> quads;
  quads->SetInputConnection(0, base->GetOutputPort(0));
  quads->SetPatchLayoutConnection(base->GetOutputPort(1));
  quads->SetResolution(resolution > 0
      ? resolution
      : tqm::automaticTemplateResolution(static_cast<int>(mesh->GetNumberOfPoints()),
          static_cast<int>(base->GetOutput()->GetNumberOfPolys())));
  if (quads->GetExecutive()->Update() != 1)
  {
    state.SkipWithError("stage 3 failed");
    return;
  }
  vtkNew<vtkQuadMeshSmoothing> smoothing;
  smoothing->SetInputConnection(0, quads->GetOutputPort());
  smoothing->SetSurfaceData(mesh);
  smoothing->SetFeaturesData(features);
  smoothing->SetNumberOfThreads(filterThreads());
  for (auto _ : state)
  {
    smoothing->Modified();
    if (smoothing->GetExecutive()->Update() != 1)
    {
      state.SkipWithError("stage 4 failed");
      return;
    }
  }
  vtkPolyData* output = smoothing->GetOutput();
  state.counters["quads"] = static_cast<double>(output->GetNumberOfCells());
  if (vtkDataArray* sweeps = output->GetFieldData()->GetArray("SmoothingIterations"))
  {
    state.counters["sweeps"] = sweeps->GetTuple1(0);
  }
}

/// `name` with the feature file `features` (or 80 farthest sites when null) at `resolution`.
const auto Smooth = onSharedInput<run>;
} // namespace

TQM_BENCHMARK_SHARED_INPUTS(Smooth);

BENCHMARK_MAIN();
