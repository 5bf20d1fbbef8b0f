#include "BaseTriangulationConstruction.h"

#include "IncrementalHarmonicDecomposition.h"
#include "LinearSubdivision.h"
#include "MeanValueCache.h"
#include "Stopwatch.h"
#include "WideCornerFlips.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <set>
#include <sstream>

namespace tqm
{

namespace
{
/// Per vertex: 1 on a boundary loop.
std::vector<char> boundaryVertices(const SurfaceMesh& mesh)
{
  std::vector<char> onBoundary(mesh.vertexCount(), 0);
  for (const auto& loop : mesh.boundaryLoops())
  {
    for (int v : loop)
    {
      onBoundary[v] = 1;
    }
  }
  return onBoundary;
}

/// Edge-path distance from the nearest feature vertex, for every vertex, kept from round to round
/// on one mesh. Rounds only add sites, and a new source only lowers distances, so a round runs
/// Dijkstra from its new feature vertices alone: the same values as from all of them (sums and
/// minima of doubles are monotone). Should a source be gone, it starts again.
class FeatureDistance
{
public:
  explicit FeatureDistance(const SurfaceMesh& mesh)
    : Mesh(mesh)
  {
  }

  /// The distances for `features`, which are features of this object's mesh.
  const std::vector<double>& of(const FeatureSet& features)
  {
    const int n = this->Mesh.vertexCount();
    bool dropped = this->Distance.empty();
    for (int v = 0; v < n && !dropped; ++v)
    {
      dropped = this->Source[v] && features.VertexFeature[v] < 0;
    }
    if (dropped)
    {
      this->Distance.assign(n, std::numeric_limits<double>::infinity());
      this->Source.assign(n, 0);
    }
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for (int v = 0; v < n; ++v)
    {
      if (features.VertexFeature[v] >= 0 && !this->Source[v])
      {
        this->Source[v] = 1;
        this->Distance[v] = 0.0;
        queue.emplace(0.0, v);
      }
    }
    const Eigen::MatrixX3d& V = this->Mesh.positions();
    while (!queue.empty())
    {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > this->Distance[v])
      {
        continue;
      }
      for (const int* u = this->Mesh.neighborsBegin(v); u != this->Mesh.neighborsEnd(v); ++u)
      {
        const double du = d + (V.row(*u) - V.row(v)).norm();
        if (du < this->Distance[*u])
        {
          this->Distance[*u] = du;
          queue.emplace(du, *u);
        }
      }
    }
    return this->Distance;
  }

private:
  const SurfaceMesh& Mesh;
  std::vector<double> Distance;
  std::vector<char> Source;
};

/// The problems sites are inserted for: derived problems (edges, fans, Euler characteristic) follow
/// from the cells' own, so those count only when nothing else is wrong.
std::vector<BaseTriangulationProblem> insertionProblems(
  const std::vector<BaseTriangulationProblem>& problems)
{
  std::vector<BaseTriangulationProblem> roots;
  std::copy_if(problems.begin(),
    problems.end(),
    std::back_inserter(roots),
    [](const BaseTriangulationProblem& problem) { return problem.Root; });
  return roots.empty() ? problems : roots;
}

/// One new site per problem: the free vertex farthest from all features among the vertices of the
/// faces concerned (where two cells meet a second time), else of the cells concerned; a problem
/// naming neither takes the farthest vertex of the whole surface (`distance`: from the features).
std::vector<int> sitesToInsert(const SurfaceMesh& mesh,
  const BaseTriangulationResult& result,
  const std::vector<double>& distance)
{
  const std::vector<char> onBoundary = boundaryVertices(mesh);
  std::set<int> chosen;
  std::vector<std::vector<int>> cellVertices(result.Labeling.Vertices.size());
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    cellVertices[result.Labeling.Label[v]].push_back(v);
  }
  std::vector<int> all(mesh.vertexCount());
  std::iota(all.begin(), all.end(), 0);
  for (const BaseTriangulationProblem& problem : insertionProblems(result.Problems))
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

/// The surface area of a face of the patch layout.
double layoutFaceArea(const PatchLayout& layout, size_t f)
{
  const auto& c = layout.Faces[f];
  return 0.5 *
    (layout.Positions[c[1]] - layout.Positions[c[0]])
      .cross(layout.Positions[c[2]] - layout.Positions[c[0]])
      .norm();
}

/// The surface area of every patch.
std::vector<double> patchAreas(const PatchLayout& layout, size_t patchCount)
{
  std::vector<double> area(patchCount, 0.0);
  for (size_t f = 0; f < layout.Faces.size(); ++f)
  {
    area[layout.FacePatch[f]] += layoutFaceArea(layout, f);
  }
  return area;
}

/// The free vertices (not on a feature nor the boundary) among `candidates`.
std::vector<int> freeVertices(const SurfaceMesh& mesh, const std::set<int>& candidates)
{
  const std::vector<char> onBoundary = boundaryVertices(mesh);
  std::vector<int> chosen;
  for (int v : candidates)
  {
    if (!onBoundary[v])
    {
      chosen.push_back(v);
    }
  }
  return chosen;
}

/// Per patch whose map squeezes more than 15 % of its area more than 10 times (relative to the
/// patch's mean), the free vertex farthest from all features (`distance`) on its most squeezed
/// face.
std::vector<int> compressedPatchSites(const SurfaceMesh& mesh,
  const BaseTriangulationResult& result,
  const std::vector<double>& distance)
{
  const PatchLayout& layout = result.Layout;
  const size_t nt = result.Triangulation.Triangles.size();
  const auto areaUV = [&](size_t f)
  {
    const auto& c = layout.PatchFaces[f];
    const Eigen::RowVector3d a = layout.PatchVertexCoordinates.row(c[0]);
    const Eigen::RowVector3d b = layout.PatchVertexCoordinates.row(c[1]);
    const Eigen::RowVector3d d = layout.PatchVertexCoordinates.row(c[2]);
    return 0.5 * std::abs((b(1) - a(1)) * (d(2) - a(2)) - (b(2) - a(2)) * (d(1) - a(1)));
  };
  const std::vector<double> patchArea = patchAreas(layout, nt);
  std::vector<double> squeezed(nt, 0.0);
  std::vector<int> worstFace(nt, -1);
  std::vector<double> worstRatio(nt, 0.0);
  constexpr double limit = 10.0;
  for (size_t f = 0; f < layout.Faces.size(); ++f)
  {
    const int t = layout.FacePatch[f];
    // The base triangle's area is 1/2 in barycentric coordinates.
    const double area = layoutFaceArea(layout, f);
    const double ratio = (area / patchArea[t]) / std::max(areaUV(f) / 0.5, 1e-300);
    if (ratio > limit)
    {
      squeezed[t] += area;
    }
    if (ratio > worstRatio[t])
    {
      worstRatio[t] = ratio;
      worstFace[t] = static_cast<int>(f);
    }
  }
  std::set<int> sites;
  for (size_t t = 0; t < nt; ++t)
  {
    if (squeezed[t] <= 0.15 * patchArea[t] || worstFace[t] < 0)
    {
      continue;
    }
    int best = -1;
    for (int c = 0; c < 3; ++c)
    {
      const int v = mesh.faces()(layout.FaceOrigin[worstFace[t]], c);
      if (distance[v] > 0.0 && (best < 0 || distance[v] > distance[best]))
      {
        best = v;
      }
    }
    if (best >= 0)
    {
      sites.insert(best);
    }
  }
  return freeVertices(mesh, sites);
}

/// Per marked patch, its free vertex farthest from all features (`distance`): a site there splits
/// the patch.
std::vector<int> farthestInPatches(const SurfaceMesh& mesh,
  const BaseTriangulationResult& result,
  const std::vector<char>& marked,
  const std::vector<double>& distance)
{
  const PatchLayout& layout = result.Layout;
  std::vector<int> farthest(marked.size(), -1);
  for (size_t f = 0; f < layout.Faces.size(); ++f)
  {
    const int t = layout.FacePatch[f];
    for (int c = 0; c < 3 && marked[t]; ++c)
    {
      const int v = mesh.faces()(layout.FaceOrigin[f], c);
      if (distance[v] > 0.0 && (farthest[t] < 0 || distance[v] > distance[farthest[t]]))
      {
        farthest[t] = v;
      }
    }
  }
  std::set<int> sites;
  for (int v : farthest)
  {
    if (v >= 0)
    {
      sites.insert(v);
    }
  }
  return freeVertices(mesh, sites);
}

/// The patches larger than `ratio` times the median patch: the templates put as many quads in
/// every patch, so patches of very different sizes give quads of very different sizes, and the
/// largest ones cut across the surface.
std::vector<char> largePatches(const BaseTriangulationResult& result, double ratio)
{
  const std::vector<double> area = patchAreas(result.Layout, result.Triangulation.Triangles.size());
  std::vector<char> large(area.size(), 0);
  if (!(ratio > 0.0) || area.empty())
  {
    return large;
  }
  std::vector<double> sorted = area;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = ratio * sorted[sorted.size() / 2];
  for (size_t t = 0; t < area.size(); ++t)
  {
    large[t] = area[t] > limit;
  }
  return large;
}

/// The patches away from curves and boundaries with a corner wider than a straight angle on the
/// surface: non-convex there, their template's corner quads fold.
std::vector<char> wideCornerPatches(const BaseTriangulationResult& result)
{
  const BaseTriangulation& T = result.Triangulation;
  const std::vector<std::array<double, 3>> angle =
    patchCornerAngles(result.Layout.Positions, result.Layout.Faces, result.Layout.FacePatch, T);
  std::vector<char> wide(T.Triangles.size(), 0);
  for (size_t t = 0; t < wide.size(); ++t)
  {
    bool nearCurve = false;
    for (int k = 0; k < 3; ++k)
    {
      const int e = T.findEdge(T.Triangles[t][k], T.Triangles[t][(k + 1) % 3]);
      nearCurve = nearCurve || (e >= 0 && (T.EdgeFeature[e] >= 0 || T.EdgeOnBoundary[e]));
    }
    wide[t] = !nearCurve && *std::max_element(angle[t].begin(), angle[t].end()) > M_PI;
  }
  return wide;
}

/// The last step, once sites are in: the layout again, with T's edges flipped where patches have
/// wide corners (only then: sites split wide patches on smooth surfaces better than flips, so
/// site insertion looks at the dual of the cells). Nothing to flip, nothing to do. Should the
/// flips fail, the valid T and layout without them stay, and FlipFailure says why.
void flipWideCornersOfResult(BaseTriangulationResult& result,
  const BaseTriangulationOptions& options,
  MeanValueCache& cache)
{
  const double wideAngle = options.FlipAngle * M_PI / 180.0;
  const PatchLayout& layout = result.Layout;
  if (options.FlipAngle >= 360.0 ||
    !hasWideCornerFlip(result.Triangulation,
      patchCornerAngles(layout.Positions, layout.Faces, layout.FacePatch, result.Triangulation),
      wideAngle))
  {
    return;
  }
  Stopwatch clock;
  BaseTriangulation T = result.Triangulation;
  PatchLayout flipped;
  const Status status = buildPatchLayout(
    result.Mesh, result.Features, result.Labeling, T, flipped, wideAngle, &cache, options.Parallel);
  result.LayoutSeconds += clock.lap();
  if (!status)
  {
    result.FlipFailure = status.message();
    return;
  }
  result.Triangulation = std::move(T);
  result.Layout = std::move(flipped);
}

/// The cells of each problem sites are inserted for, each cell named by its base vertex's mesh
/// vertex: the numbers of base vertices shift as sites are added, these do not.
std::set<std::vector<int>> problemCells(const BaseTriangulationResult& result)
{
  std::set<std::vector<int>> named;
  for (const BaseTriangulationProblem& problem : insertionProblems(result.Problems))
  {
    std::vector<int> cells;
    for (int b : problem.Cells)
    {
      cells.push_back(result.Labeling.Vertices[b].MeshVertex);
    }
    std::sort(cells.begin(), cells.end());
    named.insert(cells);
  }
  return named;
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
  const ProgressCallback& progress,
  MeanValueCache& cache)
{
  FeatureInput current = input;
  result.InsertedSites.clear();
  IncrementalHarmonicDecomposition incremental;
  FeatureDistance fromFeatures(mesh); // mesh is result.Mesh: used only while result holds it
  // Sites inserted into a valid T only improve it; should they lead nowhere, the last valid T (as
  // it was before them) is the result. It is kept without the mesh, which the rounds never change
  // (a second copy was 50 MB at 288K vertices, held through the next layout: stage 2's peak).
  std::optional<BaseTriangulationResult> lastValid;
  const auto keepValid = [&]()
  {
    SurfaceMesh kept = std::move(result.Mesh); // (`mesh`, the same object, is not read meanwhile)
    lastValid = result;
    result.Mesh = std::move(kept);
  };
  int improvements = 0;
  constexpr int maxImprovements = 6;
  // Once a valid T is kept, a problem of the same cells in this many rounds in a row (a site
  // inserted for it in each) is taken as one sites there do not remove: the kept T stands, as when
  // the rounds run out, only sooner (fandisk with a crease ending beside another, before such ends
  // were joined, went through all 40 rounds so). Before any valid T the rounds go on: camelhead
  // Loop-subdivided twice, with 80 sites, has a problem for more than 8 rounds and then a T.
  constexpr int persistentRounds = 8;
  std::map<std::vector<int>, int> persisting; // cells -> rounds in a row
  const auto lastValidOr = [&](Outcome outcome)
  {
    if (!lastValid)
    {
      return outcome;
    }
    BaseTriangulationResult& valid = *lastValid;
    valid.Mesh = std::move(result.Mesh);
    valid.Rounds = result.Rounds;
    valid.HarmonicSeconds = result.HarmonicSeconds;
    valid.TriangulationSeconds = result.TriangulationSeconds;
    valid.InsertionSeconds = result.InsertionSeconds;
    valid.LayoutSeconds = result.LayoutSeconds;
    result = std::move(valid);
    lastValid.reset();
    status = Status();
    return Outcome::Valid;
  };
  for (int round = 1; round <= std::max(1, options.MaxRounds); ++round)
  {
    ++result.Rounds;
    Stopwatch clock;
    status = buildFeatureSet(mesh, current, result.Features);
    if (!status && round == 1)
    {
      status = Status::Error("invalid features: " + status.message()); // the user's
    }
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
    if (result.Refinements == 0 && round == 1)
    {
      result.First.Features = result.Features;
      result.First.Label = result.Harmonic.Label;
      result.First.LaplacianSeconds = result.Harmonic.LaplacianSeconds;
      result.First.FactorSeconds = result.Harmonic.FactorSeconds;
      result.First.SolveSeconds = result.Harmonic.SolveSeconds;
      result.First.DegenerateFaces = result.Harmonic.DegenerateFaces;
      decompositionTopology(
        mesh, result.First.Label, result.First.Features.size(), result.First.Topology);
    }
    baseVertexLabeling(mesh, result.Features, result.Harmonic.Label, result.Labeling);
    extractBaseTriangulation(
      mesh, result.Features, result.Labeling, result.Triangulation, result.Problems);
    result.TriangulationSeconds += clock.lap();
    if (result.Problems.empty())
    {
      status = buildPatchLayout(mesh,
        result.Features,
        result.Labeling,
        result.Triangulation,
        result.Layout,
        std::numeric_limits<double>::infinity(),
        &cache,
        options.Parallel);
      result.LayoutSeconds += clock.lap();
      if (!status)
      {
        return Outcome::Failed;
      }
      // A patch that squeezes much of its surface into a sliver of its base triangle would get
      // almost no template points there, a patch much larger than most would get coarse quads, a
      // non-convex one folded quads: give them sites (while rounds remain).
      std::vector<int> sites;
      if (options.AutoInsertSites && round < options.MaxRounds && improvements < maxImprovements)
      {
        const std::vector<double>& distance = fromFeatures.of(result.Features);
        sites = compressedPatchSites(mesh, result, distance);
        std::vector<char> marked = largePatches(result, options.MaxPatchAreaRatio);
        const std::vector<char> wide = wideCornerPatches(result);
        for (size_t t = 0; t < marked.size(); ++t)
        {
          marked[t] = marked[t] || wide[t];
        }
        for (int v : farthestInPatches(mesh, result, marked, distance))
        {
          if (std::find(sites.begin(), sites.end(), v) == sites.end())
          {
            sites.push_back(v);
          }
        }
      }
      if (sites.empty())
      {
        return Outcome::Valid;
      }
      keepValid();
      ++improvements;
      current.Sites.insert(current.Sites.end(), sites.begin(), sites.end());
      result.InsertedSites.insert(result.InsertedSites.end(), sites.begin(), sites.end());
      result.InsertionSeconds += clock.lap();
      continue;
    }
    if (!options.AutoInsertSites)
    {
      status = Status::Error("no valid base triangulation (automatic site insertion is off): " +
        describeProblems(result.Problems));
      return Outcome::Failed;
    }
    const std::vector<int> sites = sitesToInsert(mesh, result, fromFeatures.of(result.Features));
    result.InsertionSeconds += clock.lap();
    std::map<std::vector<int>, int> seen;
    bool persistent = false;
    for (const std::vector<int>& cells : problemCells(result))
    {
      const int rounds = seen[cells] = persisting[cells] + 1;
      persistent = persistent || rounds >= persistentRounds;
    }
    persisting.swap(seen);
    if (persistent && lastValid)
    {
      return lastValidOr(Outcome::Valid);
    }
    if (sites.empty())
    {
      status =
        Status::Error("no valid base triangulation, and no free vertex left to insert a site: " +
          describeProblems(result.Problems));
      return lastValidOr(Outcome::Stuck);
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
  return lastValidOr(Outcome::Stuck);
}
} // namespace

Status constructBaseTriangulation(SurfaceMesh mesh,
  const FeatureInput& input,
  const BaseTriangulationOptions& options,
  BaseTriangulationResult& result,
  const ProgressCallback& progress)
{
  result = BaseTriangulationResult();
  result.Mesh = std::move(mesh);
  // The layouts of the rounds and of the flips share their unchanged cells' and patches' maps.
  MeanValueCache cache;
  for (;;)
  {
    Status status;
    const Outcome outcome =
      insertSitesUntilValid(result.Mesh, input, options, result, status, progress, cache);
    if (outcome == Outcome::Valid)
    {
      flipWideCornersOfResult(result, options, cache);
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
