// Stage 2 (stage 1, vertex splits, T, site insertion until T is valid, the patch layout), with
// 80 farthest-point sites, on a ~25K-vertex mesh (armadillo), a ~72K one and a ~288K one
// (fertility, Loop-subdivided twice and three times):
//
//   build/Utilities/Benchmarks/BenchmarkBaseTriangulation --benchmark_repetitions=5
//
// Counters: rounds (stage-1 runs) and inserted sites. PatchLayout times the map from the surface
// onto a valid T alone (refinement along the cells, mean value maps of the cells, chords,
// patches and their mean value parametrization). Needs ../shared/data; skips without it.
#include "BaseTriangulationConstruction.h"
#include "BenchmarkCases.h"

#include <benchmark/benchmark.h>

namespace
{
using namespace tqm::benchmarks;

void BaseTriangulation(benchmark::State& state, const char* name, int subdivisions)
{
  CoreCase c;
  if (!setUp(state, name, subdivisions, c))
  {
    return;
  }
  tqm::BaseTriangulationResult result;
  for (auto _ : state)
  {
    if (!tqm::constructBaseTriangulation(
          c.Surface, c.Input, tqm::BaseTriangulationOptions(), result))
    {
      state.SkipWithError("no valid base triangulation");
      return;
    }
  }
  state.counters["rounds"] = result.Rounds;
  state.counters["inserted"] = static_cast<double>(result.InsertedSites.size());
  state.counters["base_triangles"] = static_cast<double>(result.Triangulation.Triangles.size());
  state.counters["harmonic_s"] = result.HarmonicSeconds;
  state.counters["T_s"] = result.TriangulationSeconds;
  state.counters["insertion_s"] = result.InsertionSeconds;
  state.counters["layout_s"] = result.LayoutSeconds;
}
void PatchLayout(benchmark::State& state, const char* name, int subdivisions)
{
  CoreCase c;
  if (!setUp(state, name, subdivisions, c))
  {
    return;
  }
  tqm::BaseTriangulationResult result;
  if (!tqm::constructBaseTriangulation(c.Surface, c.Input, tqm::BaseTriangulationOptions(), result))
  {
    state.SkipWithError("no valid base triangulation");
    return;
  }
  // The result's T may have flipped edges: the layout starts from the dual of the cells (which it
  // leaves as it is, flipping nothing).
  tqm::BaseTriangulation T;
  std::vector<tqm::BaseTriangulationProblem> problems;
  tqm::extractBaseTriangulation(result.Mesh, result.Features, result.Labeling, T, problems);
  tqm::PatchLayout layout;
  for (auto _ : state)
  {
    if (!problems.empty() ||
      !tqm::buildPatchLayout(result.Mesh, result.Features, result.Labeling, T, layout))
    {
      state.SkipWithError("no patch layout");
      return;
    }
  }
  state.counters["patch_faces"] = static_cast<double>(layout.Faces.size());
}
} // namespace

BENCHMARK_CAPTURE(PatchLayout, armadillo_26K_80sites, "armadillo.off", 0)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PatchLayout, fertility_loop2_72K_80sites, "fertility.off", 2)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BaseTriangulation, armadillo_26K_80sites, "armadillo.off", 0)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BaseTriangulation, fertility_loop2_72K_80sites, "fertility.off", 2)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BaseTriangulation, fertility_loop3_288K_80sites, "fertility.off", 3)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(1);

BENCHMARK_MAIN();
