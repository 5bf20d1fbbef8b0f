#include "BaseTriangulationConstruction.h"

#include "IncrementalHarmonicDecomposition.h"
#include "LinearSubdivision.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <set>
#include <sstream>

namespace tqm
{

namespace
{
/// Seconds since construction or the last lap.
class Stopwatch
{
public:
  double lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - this->Start).count();
    this->Start = now;
    return seconds;
  }

private:
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};

/// Edge-path distance from the nearest feature vertex, for every vertex.
std::vector<double> distanceFromFeatures(const SurfaceMesh& mesh, const FeatureSet& features)
{
  const Eigen::MatrixX3d& V = mesh.positions();
  std::vector<double> distance(mesh.vertexCount(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    if (features.VertexFeature[v] >= 0)
    {
      distance[v] = 0.0;
      queue.emplace(0.0, v);
    }
  }
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v])
    {
      continue;
    }
    for (const int* n = mesh.neighborsBegin(v); n != mesh.neighborsEnd(v); ++n)
    {
      const double nd = d + (V.row(*n) - V.row(v)).norm();
      if (nd < distance[*n])
      {
        distance[*n] = nd;
        queue.emplace(nd, *n);
      }
    }
  }
  return distance;
}

/// One new site per problem: the free vertex farthest from all features among the vertices of the
/// faces concerned (where two cells meet a second time), else of the cells concerned; a problem
/// naming neither takes the farthest vertex of the whole surface.
std::vector<int> sitesToInsert(const SurfaceMesh& mesh, const BaseTriangulationResult& result)
{
  const std::vector<double> distance = distanceFromFeatures(mesh, result.Features);
  std::vector<char> onBoundary(mesh.vertexCount(), 0);
  for (const auto& loop : mesh.boundaryLoops())
  {
    for (int v : loop)
    {
      onBoundary[v] = 1;
    }
  }
  std::set<int> chosen;
  // Derived problems (edges, fans, Euler characteristic) follow from the cells' own; insert for
  // those only when nothing else is wrong.
  std::vector<BaseTriangulationProblem> roots;
  for (const BaseTriangulationProblem& problem : result.Problems)
  {
    if (problem.Root)
    {
      roots.push_back(problem);
    }
  }
  std::vector<std::vector<int>> cellVertices(result.Labeling.Vertices.size());
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    cellVertices[result.Labeling.Label[v]].push_back(v);
  }
  std::vector<int> all(mesh.vertexCount());
  std::iota(all.begin(), all.end(), 0);
  for (const BaseTriangulationProblem& problem : roots.empty() ? result.Problems : roots)
  {
    // The candidates, level by level: the faces' vertices; when none of them is free, the cells';
    // then the vertices next to the cells (a cell may hold nothing but curve vertices).
    std::vector<std::vector<int>> levels(3);
    for (int f : problem.Faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        levels[0].push_back(mesh.faces()(f, c));
      }
    }
    for (int cell : problem.Cells)
    {
      levels[1].insert(levels[1].end(), cellVertices[cell].begin(), cellVertices[cell].end());
    }
    if (problem.Cells.empty())
    {
      levels[1] = all;
    }
    for (int v : levels[1])
    {
      levels[2].insert(levels[2].end(), mesh.neighborsBegin(v), mesh.neighborsEnd(v));
    }
    int best = -1;
    for (const std::vector<int>& candidates : levels)
    {
      for (int v : candidates)
      {
        // Ties go to the smaller vertex, whatever the order of the candidates.
        if (!onBoundary[v] && distance[v] > 0.0 && !chosen.count(v) &&
          (best < 0 || distance[v] > distance[best] || (distance[v] == distance[best] && v < best)))
        {
          best = v;
        }
      }
      if (best >= 0)
      {
        break;
      }
    }
    if (best >= 0)
    {
      chosen.insert(best);
    }
  }
  return std::vector<int>(chosen.begin(), chosen.end());
}

std::string describeProblems(const std::vector<BaseTriangulationProblem>& problems)
{
  std::ostringstream s;
  const size_t shown = std::min<size_t>(problems.size(), 5);
  for (size_t i = 0; i < shown; ++i)
  {
    s << (i ? "; " : "") << problems[i].Description;
  }
  if (problems.size() > shown)
  {
    s << "; and " << problems.size() - shown << " more";
  }
  return s.str();
}
} // namespace

namespace
{
enum class Outcome
{
  Valid,
  Failed, ///< bad input, or insertion switched off: final
  Stuck,  ///< insertion ran out of rounds or of free vertices: a finer mesh may help
};

/// Rounds of stage 1, T and site insertion on one mesh.
Outcome insertSitesUntilValid(const SurfaceMesh& mesh,
  const FeatureInput& input,
  const BaseTriangulationOptions& options,
  BaseTriangulationResult& result,
  Status& status,
  const ProgressCallback& progress)
{
  FeatureInput current = input;
  result.InsertedSites.clear();
  IncrementalHarmonicDecomposition incremental;
  for (int round = 1; round <= std::max(1, options.MaxRounds); ++round)
  {
    ++result.Rounds;
    Stopwatch clock;
    status = buildFeatureSet(mesh, current, result.Features);
    if (status)
    {
      // Later rounds correct the first round's functions for the inserted sites; should that not
      // apply (it always should), decompose afresh.
      const bool updated = round > 1 &&
        incremental.update(result.Features, result.InsertedSites, result.Harmonic).ok();
      status = updated
        ? status
        : incremental.initialize(mesh, result.Features, options.Harmonic, result.Harmonic);
    }
    if (!status)
    {
      return Outcome::Failed;
    }
    result.HarmonicSeconds += clock.lap();
    baseVertexLabeling(mesh, result.Features, result.Harmonic.Label, result.Labeling);
    extractBaseTriangulation(
      mesh, result.Features, result.Labeling, result.Triangulation, result.Problems);
    result.TriangulationSeconds += clock.lap();
    if (result.Problems.empty())
    {
      return Outcome::Valid;
    }
    if (!options.AutoInsertSites)
    {
      status = Status::Error("no valid base triangulation (automatic site insertion is off): " +
        describeProblems(result.Problems));
      return Outcome::Failed;
    }
    const std::vector<int> sites = sitesToInsert(mesh, result);
    result.InsertionSeconds += clock.lap();
    if (sites.empty())
    {
      status =
        Status::Error("no valid base triangulation, and no free vertex left to insert a site: " +
          describeProblems(result.Problems));
      return Outcome::Stuck;
    }
    current.Sites.insert(current.Sites.end(), sites.begin(), sites.end());
    result.InsertedSites.insert(result.InsertedSites.end(), sites.begin(), sites.end());
    if (progress && !progress(static_cast<double>(round) / options.MaxRounds))
    {
      status = Status::Error("aborted");
      return Outcome::Failed;
    }
  }
  std::ostringstream msg;
  msg << "no valid base triangulation after " << options.MaxRounds << " rounds and "
      << result.InsertedSites.size() << " inserted sites: " << describeProblems(result.Problems);
  status = Status::Error(msg.str());
  return Outcome::Stuck;
}
} // namespace

Status constructBaseTriangulation(const SurfaceMesh& mesh,
  const FeatureInput& input,
  const BaseTriangulationOptions& options,
  BaseTriangulationResult& result,
  const ProgressCallback& progress)
{
  result = BaseTriangulationResult();
  result.Mesh = mesh;
  for (;;)
  {
    Status status;
    const Outcome outcome =
      insertSitesUntilValid(result.Mesh, input, options, result, status, progress);
    if (outcome == Outcome::Valid)
    {
      Stopwatch clock;
      status = buildPatchLayout(
        result.Mesh, result.Features, result.Labeling, result.Triangulation, result.Layout);
      result.LayoutSeconds = clock.lap();
      return status;
    }
    if (outcome == Outcome::Failed || result.Refinements >= options.MaxRefinements)
    {
      return status;
    }
    // Too coarse for the features: split every triangle in four (vertex ids stay) and start again.
    SurfaceMesh refined;
    if (Status st = linearSubdivision(result.Mesh, refined); !st)
    {
      return st;
    }
    result.Mesh = std::move(refined);
    ++result.Refinements;
  }
}

} // namespace tqm
