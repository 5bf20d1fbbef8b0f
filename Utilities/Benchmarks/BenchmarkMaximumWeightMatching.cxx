// The weighted blossom matching on the graphs stage 3 matches: duals of closed triangle meshes
// (cubic graphs), here of the icosahedron split 1-to-4 k times (1280, 5120 and 20480 nodes), with
// random weights:
//
//   build/Utilities/Benchmarks/BenchmarkMaximumWeightMatching --benchmark_repetitions=5
//
// Goal (issue 4): 1K nodes under 10 ms, 10K under 0.2 s. Counter: matched nodes.
#include "MaximumWeightMatching.h"

#include <vtkCellArray.h>
#include <vtkLinearSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPlatonicSolidSource.h>
#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

#include <map>
#include <random>

namespace
{
/// The dual graph of the icosahedron split `levels` times, with weights in [0, 1000].
std::vector<tqm::WeightedEdge> icosahedronDual(int levels, int& nodes)
{
  vtkNew<vtkPlatonicSolidSource> solid;
  solid->SetSolidTypeToIcosahedron();
  vtkNew<vtkLinearSubdivisionFilter> split;
  split->SetInputConnection(solid->GetOutputPort());
  split->SetNumberOfSubdivisions(levels);
  split->Update();
  vtkPolyData* mesh = split->GetOutput();
  nodes = static_cast<int>(mesh->GetNumberOfPolys());
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeFace;
  std::vector<tqm::WeightedEdge> edges;
  std::mt19937 random(levels);
  std::uniform_int_distribution<int> weight(0, 1000);
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType f = 0; f < nodes; ++f)
  {
    mesh->GetCellPoints(f, npts, pts);
    for (int c = 0; c < 3; ++c)
    {
      const auto [it, inserted] =
        edgeFace.emplace(std::minmax(pts[c], pts[(c + 1) % 3]), static_cast<int>(f));
      if (!inserted)
      {
        edges.push_back({ it->second, static_cast<int>(f), weight(random) });
      }
    }
  }
  return edges;
}

void Matching(benchmark::State& state, tqm::MatchingObjective objective)
{
  int nodes = 0;
  const std::vector<tqm::WeightedEdge> edges =
    icosahedronDual(static_cast<int>(state.range(0)), nodes);
  std::vector<int> mate;
  for (auto _ : state)
  {
    mate = tqm::maximumWeightMatching(nodes, edges, objective);
    benchmark::DoNotOptimize(mate.data());
  }
  state.counters["nodes"] = nodes;
  state.counters["matched"] = static_cast<double>(nodes - std::count(mate.begin(), mate.end(), -1));
}
} // namespace

BENCHMARK_CAPTURE(Matching, weight, tqm::MatchingObjective::MaximumWeight)
  ->DenseRange(3, 5)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Matching,
  weight_of_maximum_cardinality,
  tqm::MatchingObjective::MaximumWeightMaximumCardinality)
  ->DenseRange(3, 5)
  ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
