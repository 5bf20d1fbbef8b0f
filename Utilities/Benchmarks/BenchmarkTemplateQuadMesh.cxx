// Stage 3 after a valid stage 2 (armadillo, 26K vertices, 80 farthest-point sites): the pairing of
// T's triangles, and the quad mesh with its points placed on the surface at resolutions giving
// about 25K and 100K points:
//
//   build/Utilities/Benchmarks/BenchmarkTemplateQuadMesh --benchmark_repetitions=5
//
// Goal (issue 4): placing 100K template points under 0.2 s. Needs ../shared/data; skips without it.
#include "BaseTriangulationConstruction.h"
#include "BenchmarkCases.h"
#include "TemplateQuadMesh.h"

#include <benchmark/benchmark.h>

namespace
{
using namespace tqm::benchmarks;

struct StageTwo
{
  tqm::BaseDomain Domain;
  std::vector<std::array<int, 2>> Aligned;
};

bool stageTwo(benchmark::State& state, StageTwo& s)
{
  CoreCase c;
  if (!setUp(state, "armadillo.off", 0, c))
  {
    return false;
  }
  tqm::BaseTriangulationResult result;
  if (!tqm::constructBaseTriangulation(
        c.Surface, c.Input, tqm::BaseTriangulationOptions(), result) ||
    !tqm::baseDomainFromLayout(result.Mesh, result.Triangulation, result.Layout, s.Domain))
  {
    state.SkipWithError("no stage 2");
    return false;
  }
  for (size_t e = 0; e < s.Domain.Edges.size(); ++e)
  {
    if (s.Domain.EdgeCurve[e] != -1)
    {
      s.Aligned.push_back(s.Domain.Edges[e]);
    }
  }
  return true;
}

void Arrangement(benchmark::State& state)
{
  StageTwo s;
  if (!stageTwo(state, s))
  {
    return;
  }
  tqm::TemplateArrangement arrangement;
  const std::vector<std::array<double, 3>> cornerAngles = s.Domain.cornerAngles();
  for (auto _ : state)
  {
    tqm::arrangeTemplates(s.Domain.Vertices,
      s.Domain.Triangles,
      cornerAngles,
      s.Aligned,
      tqm::TemplateArrangementOptions(),
      arrangement);
  }
  state.counters["triangles"] = static_cast<double>(s.Domain.Triangles.size());
  state.counters["singular"] = arrangement.SingularCount;
}

void QuadMesh(benchmark::State& state)
{
  StageTwo s;
  if (!stageTwo(state, s))
  {
    return;
  }
  tqm::TemplateArrangement arrangement;
  tqm::arrangeTemplates(s.Domain.Vertices,
    s.Domain.Triangles,
    s.Domain.cornerAngles(),
    s.Aligned,
    tqm::TemplateArrangementOptions(),
    arrangement);
  tqm::QuadMesh quads;
  for (auto _ : state)
  {
    if (!tqm::buildTemplateQuadMesh(s.Domain, arrangement, static_cast<int>(state.range(0)), quads))
    {
      state.SkipWithError("no quad mesh");
      return;
    }
  }
  state.counters["points"] = static_cast<double>(quads.Points.size());
}
} // namespace

BENCHMARK(Arrangement)->Unit(benchmark::kMillisecond);
BENCHMARK(QuadMesh)->Arg(15)->Arg(30)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
