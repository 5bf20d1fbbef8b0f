#include "FoldedQuadCollapse.h"

#include "QuadCorners.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace tqm
{

namespace
{
/// Whether a quad is inverted, or so flat that it might as well be: a worst corner (scaled
/// Jacobian against its own normal) at or below 1e-6, a corner within 0.0001 degrees of 0 or 180
/// (rocker-arm-sharp40 at resolution 24 kept quads with their four points in a line, at 6e-15).
bool foldedOrFlat(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& quad)
{
  return !(ownWorstCorner(points, quad) > 1e-6);
}
} // namespace

int invertedQuadCount(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads)
{
  return static_cast<int>(std::count_if(quads.begin(),
    quads.end(),
    [&](const std::array<int, 4>& quad) { return foldedOrFlat(points, quad); }));
}

namespace
{
/// The mesh around every point, and which of quad q's diagonals may go (see the header).
class CollapseSite
{
public:
  CollapseSite(const std::vector<Eigen::Vector3d>& points,
    const std::vector<std::array<int, 4>>& quads,
    const std::vector<PointConstraint>& constraints)
    : Points(points)
    , Quads(quads)
    , Constraints(constraints)
    , Around(points.size())
    , Neighbors(points.size())
    , Scratch(points)
  {
    for (size_t q = 0; q < quads.size(); ++q)
    {
      for (int c = 0; c < 4; ++c)
      {
        const int a = quads[q][c], b = quads[q][(c + 1) % 4];
        this->Around[a].push_back(static_cast<int>(q));
        this->Neighbors[a].push_back(b);
        this->Neighbors[b].push_back(a);
      }
    }
    for (auto& list : this->Neighbors)
    {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }

  /// Whether quad q's diagonal from its corner c may be collapsed, and if so which of its ends
  /// stays (`kept`; the other merges into it): either when both are free, the held one else.
  bool allows(int q, int c, int& kept) const
  {
    const auto& quad = this->Quads[q];
    const int a = quad[c], b = quad[(c + 1) % 4], e = quad[(c + 2) % 4], d = quad[(c + 3) % 4];
    // b and d each lose an edge: inside, three must stay (two make a doublet); on the boundary,
    // two (one quad at a corner).
    const auto keepsEnough = [&](int v)
    { return this->Neighbors[v].size() >= (this->interior(v) ? 4u : 3u); };
    if ((this->held(a) && this->held(e)) || !keepsEnough(b) || !keepsEnough(d) ||
      std::binary_search(this->Neighbors[a].begin(), this->Neighbors[a].end(), e))
    {
      return false;
    }
    kept = this->held(e) ? e : a;
    // The end that goes is a free interior point; the one kept may be on the boundary when held
    // there (its fan of quads, a path, takes the other's cycle in place of q: still a path).
    const int gone = kept == a ? e : a;
    if (!this->interior(gone) || !(this->interior(kept) || this->held(kept)))
    {
      return false;
    }
    const auto sharing = std::count_if(this->Around[a].begin(),
      this->Around[a].end(),
      [&](int r)
      {
        const auto& other = this->Quads[r];
        return std::find(other.begin(), other.end(), e) != other.end();
      });
    std::vector<int> common;
    std::set_intersection(this->Neighbors[a].begin(),
      this->Neighbors[a].end(),
      this->Neighbors[e].begin(),
      this->Neighbors[e].end(),
      std::back_inserter(common));
    return sharing == 1 && common.size() == 2;
  }

  /// The worst corner of the quads around a and e but q once e is merged into a, put at `place`.
  double worstAfter(int q, int a, int e, const Eigen::Vector3d& place)
  {
    this->Scratch[a] = place;
    double worst = std::numeric_limits<double>::infinity();
    for (int v : { a, e })
    {
      for (int r : this->Around[v])
      {
        if (r == q)
        {
          continue;
        }
        std::array<int, 4> quad = this->Quads[r];
        std::replace(quad.begin(), quad.end(), e, a);
        worst = std::min(worst, ownWorstCorner(this->Scratch, quad));
      }
    }
    this->Scratch[a] = this->Points[a];
    return worst;
  }

  const std::vector<int>& around(int v) const { return this->Around[v]; }

private:
  /// A point every edge of which has a quad on both sides.
  bool interior(int v) const { return this->Around[v].size() == this->Neighbors[v].size(); }
  /// A site, a curve point or a boundary point (which slides on its boundary): it may not go.
  bool held(int v) const { return this->Constraints[v].Kind != PointConstraint::Free; }

  const std::vector<Eigen::Vector3d>& Points;
  const std::vector<std::array<int, 4>>& Quads;
  const std::vector<PointConstraint>& Constraints;
  std::vector<std::vector<int>> Around, Neighbors;
  std::vector<Eigen::Vector3d> Scratch; ///< the points, one of them moved while measured
};
} // namespace

void collapseInvertedQuads(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<PointConstraint>& constraints,
  const SurfaceProjection& project,
  CollapsedQuadMesh& result)
{
  const int n = static_cast<int>(points.size());
  const int m = static_cast<int>(quads.size());
  CollapseSite site(points, quads, constraints);
  std::vector<int> mergedInto(n); // per point: itself, or the point it merges into
  std::iota(mergedInto.begin(), mergedInto.end(), 0);
  std::vector<Eigen::Vector3d> place = points;
  std::vector<char> touched(n, 0), removed(m, 0);
  result.Collapsed = 0;
  for (int q = 0; q < m; ++q)
  {
    const auto& quad = quads[q];
    if (!foldedOrFlat(points, quad) ||
      std::any_of(quad.begin(), quad.end(), [&](int v) { return touched[v]; }))
    {
      continue;
    }
    double best = -std::numeric_limits<double>::infinity();
    int bestKept = -1, bestGone = -1;
    Eigen::Vector3d bestPlace;
    for (int c = 0; c < 2; ++c)
    {
      int kept = -1;
      if (!site.allows(q, c, kept))
      {
        continue;
      }
      const int gone = kept == quad[c] ? quad[c + 2] : quad[c];
      std::vector<Eigen::Vector3d> candidates{ points[kept] };
      if (constraints[kept].Kind == PointConstraint::Free)
      {
        int face = -1;
        Eigen::Vector3d normal;
        candidates.push_back(points[gone]);
        candidates.push_back(project(0.5 * (points[kept] + points[gone]), face, normal));
      }
      for (const Eigen::Vector3d& candidate : candidates)
      {
        const double worst = site.worstAfter(q, kept, gone, candidate);
        if (worst > best)
        {
          best = worst;
          bestKept = kept;
          bestGone = gone;
          bestPlace = candidate;
        }
      }
    }
    if (bestKept < 0)
    {
      continue;
    }
    const int a = bestKept, e = bestGone;
    mergedInto[e] = a;
    place[a] = bestPlace;
    removed[q] = 1;
    ++result.Collapsed;
    // No later collapse may see these quads, whose points and places have changed.
    for (int v : { a, e })
    {
      for (int r : site.around(v))
      {
        for (int u : quads[r])
        {
          touched[u] = 1;
        }
      }
    }
  }
  std::vector<int> index(n, -1);
  result.Points.clear();
  result.Constraints.clear();
  result.PointOrigin.clear();
  for (int v = 0; v < n; ++v)
  {
    if (mergedInto[v] == v)
    {
      index[v] = static_cast<int>(result.Points.size());
      result.Points.push_back(place[v]);
      result.Constraints.push_back(constraints[v]);
      result.PointOrigin.push_back(v);
    }
  }
  result.Quads.clear();
  result.QuadOrigin.clear();
  for (int q = 0; q < m; ++q)
  {
    if (removed[q])
    {
      continue;
    }
    std::array<int, 4> quad;
    for (int c = 0; c < 4; ++c)
    {
      quad[c] = index[mergedInto[quads[q][c]]];
    }
    result.Quads.push_back(quad);
    result.QuadOrigin.push_back(q);
  }
}

Status collapseFoldsAndSmooth(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<PointConstraint>& constraints,
  const SurfaceProjection& project,
  const std::function<Status(CollapsedQuadMesh&)>& smooth,
  int passes,
  CollapsedQuadMesh& result)
{
  result = CollapsedQuadMesh();
  int folds = invertedQuadCount(points, quads);
  if (folds == 0)
  {
    return Status();
  }
  result.Points = points;
  result.Quads = quads;
  result.Constraints = constraints;
  result.PointOrigin.resize(points.size());
  std::iota(result.PointOrigin.begin(), result.PointOrigin.end(), 0);
  result.QuadOrigin.resize(quads.size());
  std::iota(result.QuadOrigin.begin(), result.QuadOrigin.end(), 0);
  int collapsed = 0;
  for (int pass = 0; pass < passes && folds > 0; ++pass)
  {
    CollapsedQuadMesh less;
    collapseInvertedQuads(result.Points, result.Quads, result.Constraints, project, less);
    if (less.Collapsed == 0)
    {
      break;
    }
    for (int& v : less.PointOrigin)
    {
      v = result.PointOrigin[v];
    }
    for (int& q : less.QuadOrigin)
    {
      q = result.QuadOrigin[q];
    }
    if (Status st = smooth(less); !st)
    {
      return st;
    }
    // A pass is kept only when it leaves fewer folds: a merged point held where it was may fold
    // the quads it takes over, and smoothing may not open them.
    const int left = invertedQuadCount(less.Points, less.Quads);
    if (left >= folds)
    {
      break;
    }
    folds = left;
    collapsed += less.Collapsed;
    result = std::move(less);
    result.Collapsed = collapsed;
  }
  if (collapsed == 0)
  {
    result = CollapsedQuadMesh();
  }
  return Status();
}

} // namespace tqm
