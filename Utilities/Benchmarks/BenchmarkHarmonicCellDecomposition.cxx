// Stage 1 timings, each case with 80 sites placed by farthest-point sampling:
//  - StageOne: the whole vtkHarmonicCellDecomposition on a ~25K-vertex mesh (armadillo) and a
//    ~290K-vertex mesh (fertility, Loop-subdivided three times); the argument is the BlockSize (0:
//    the solver's choice);
//  - Backend: the core decomposition with each linear-solver backend, on both meshes;
//  - Parts: the mesh adjacency, the feature set, the Laplacian and the topology report.
//
//   build/Utilities/Benchmarks/BenchmarkHarmonicCellDecomposition --benchmark_repetitions=5
//
// Counters: factor and solve seconds of the last run.
// Needs ../shared/data; skips with a message without it.
#include "BenchmarkCases.h"
#include "DecompositionTopology.h"
#include "HarmonicCellDecomposition.h"
#include "PolyDataAdapters.h"
#include "vtkHarmonicCellDecomposition.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

namespace
{
using namespace tqm::benchmarks;

void StageOne(benchmark::State& state, const char* name, int subdivisions)
{
  vtkPolyData* mesh = sharedMesh(name, subdivisions);
  if (!mesh)
  {
    state.SkipWithError("../shared/data is not here");
    return;
  }
  auto features = farthestSites(mesh);
  vtkNew<vtkHarmonicCellDecomposition> filter;
  filter->SetBlockSize(static_cast<int>(state.range(0)));
  filter->SetInputData(0, mesh);
  filter->SetFeaturesData(features);
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
  }
  state.counters["vertices"] = static_cast<double>(mesh->GetNumberOfPoints());
  state.counters["factor_s"] = filter->GetFactorizationSeconds();
  state.counters["solve_s"] = filter->GetSolveSeconds();
}

void Backend(benchmark::State& state,
  tqm::PositiveDefiniteSolver::Backend backend,
  const char* name,
  int subdivisions)
{
  CoreCase c;
  if (!setUp(state, name, subdivisions, c))
  {
    return;
  }
  tqm::HarmonicCellDecompositionOptions options;
  options.Backend = backend;
  tqm::HarmonicCellDecompositionResult result;
  for (auto _ : state)
  {
    tqm::harmonicCellDecomposition(c.Surface, c.Features, options, result);
  }
  state.counters["factor_s"] = result.FactorSeconds;
  state.counters["solve_s"] = result.SolveSeconds;
}

/// The parts of the stage around the solves: 0 the mesh adjacency, 1 the features, 2 the Laplacian,
/// 3 the decomposition topology.
void Parts(benchmark::State& state, const char* name, int subdivisions)
{
  CoreCase c;
  if (!setUp(state, name, subdivisions, c))
  {
    return;
  }
  tqm::HarmonicCellDecompositionResult result;
  tqm::harmonicCellDecomposition(
    c.Surface, c.Features, tqm::HarmonicCellDecompositionOptions(), result);
  tqm::DecompositionTopology topology;
  for (auto _ : state)
  {
    switch (state.range(0))
    {
      case 0:
        tqm::surfaceMeshFromPolyData(c.Mesh, c.Surface);
        break;
      case 1:
        tqm::buildFeatureSet(c.Surface, c.Input, c.Features);
        break;
      case 2:
      {
        Eigen::SparseMatrix<double> L;
        tqm::CotangentLaplacianReport report;
        tqm::cotangentLaplacian(c.Surface, tqm::CotangentLaplacianOptions(), L, report);
        break;
      }
      default:
        tqm::decompositionTopology(c.Surface, result.Label, c.Features.size(), topology);
        break;
    }
  }
}
} // namespace

BENCHMARK_CAPTURE(Parts, armadillo_26K, "armadillo.off", 0)
  ->Arg(0)
  ->Arg(1)
  ->Arg(2)
  ->Arg(3)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Parts, fertility_loop3_288K, "fertility.off", 3)
  ->Arg(0)
  ->Arg(1)
  ->Arg(2)
  ->Arg(3)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StageOne, armadillo_26K_80sites, "armadillo.off", 0)
  ->Arg(0)
  ->Arg(4)
  ->Arg(16)
  ->Arg(80)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StageOne, fertility_loop3_288K_80sites, "fertility.off", 3)
  ->Arg(0)
  ->Arg(4)
  ->Arg(16)
  ->Arg(80)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(2);
#define TQM_BACKEND_BENCHMARKS(mode)                                                               \
  BENCHMARK_CAPTURE(                                                                               \
    Backend, mode##_26K, tqm::PositiveDefiniteSolver::Backend::mode, "armadillo.off", 0)           \
    ->Unit(benchmark::kMillisecond);                                                               \
  BENCHMARK_CAPTURE(                                                                               \
    Backend, mode##_288K, tqm::PositiveDefiniteSolver::Backend::mode, "fertility.off", 3)          \
    ->Unit(benchmark::kMillisecond)                                                                \
    ->Iterations(2)
TQM_BACKEND_BENCHMARKS(Automatic);
TQM_BACKEND_BENCHMARKS(CholmodSimplicial);
TQM_BACKEND_BENCHMARKS(CholmodSupernodal);
TQM_BACKEND_BENCHMARKS(EigenSimplicial);

BENCHMARK_MAIN();
