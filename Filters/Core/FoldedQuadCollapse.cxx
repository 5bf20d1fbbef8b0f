#include "FoldedQuadCollapse.h"

#include "CornerAngle.h"
#include "QuadCorners.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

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
    if ((this->held(a) && this->held(e)) || !this->sparesAnEdge(b) || !this->sparesAnEdge(d) ||
      this->adjacent(a, e))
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

  /// Whether point v may lose an edge: inside, three must stay (two make a doublet); on the
  /// boundary, two (one quad at a corner).
  bool sparesAnEdge(int v) const
  {
    return this->Neighbors[v].size() >= (this->interior(v) ? 4u : 3u);
  }

  /// Whether an edge joins points a and b.
  bool adjacent(int a, int b) const
  {
    return std::binary_search(this->Neighbors[a].begin(), this->Neighbors[a].end(), b);
  }

  /// The quad with the side from a to b (a before b in its order), or -1.
  int withSide(int a, int b) const
  {
    for (int r : this->Around[a])
    {
      const auto& quad = this->Quads[r];
      const auto at = std::find(quad.begin(), quad.end(), a) - quad.begin();
      if (quad[(at + 1) % 4] == b)
      {
        return r;
      }
    }
    return -1;
  }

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

/// Gives the curve points that a collapse beside their curve left with one quad on that side (its
/// corner there straight: three of its points on the curve) a second quad, by turning an edge (see
/// the header); returns how many. A flat quad with such a corner, F = (m, n, f, p) from the curve
/// point m, n and p on m's curve or its ends, f free, and H the quad across its side n-f (or f-p)
/// make a hexagon; its other diagonal from m splits it into two quads that both have a corner at
/// m. The neighbour along the curve, n (or p), gives up F, so its fan on that side must go on past
/// H (its other side in H not along the curve); f gives up an edge, so it must keep three (two on
/// the boundary). Quads are taken in order, and none touching an earlier turn, so the result
/// depends on nothing else.
int turnStraightCurveCorners(CollapsedQuadMesh& mesh)
{
  // The mesh as the turns find it: a turn changes only quads whose points are all touched, and
  // nothing about a touched point is looked up again.
  const CollapseSite site(mesh.Points, mesh.Quads, mesh.Constraints);
  const int count = static_cast<int>(mesh.Points.size());
  const auto kind = [&](int v) { return mesh.Constraints[v].Kind; };
  // The corner at m, between sides to `previous` and `next`, straight (within 1 degree).
  const auto straight = [&](int m, int previous, int next)
  {
    return cornerAngle(mesh.Points[m], mesh.Points[previous], mesh.Points[next]) >=
      M_PI * (1.0 - 1.0 / 180.0);
  };
  // A neighbour of m along its curve: on it, or an end (a fixed point).
  const auto alongCurve = [&](int m, int v)
  { return kind(v) == kind(m) || kind(v) == PointConstraint::Fixed; };
  std::vector<char> touched(count, 0);
  int turned = 0;
  for (size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    const auto& quad = mesh.Quads[q];
    if (!foldedOrFlat(mesh.Points, quad) ||
      std::any_of(quad.begin(), quad.end(), [&](int v) { return touched[v]; }))
    {
      continue;
    }
    for (int c = 0; c < 4; ++c)
    {
      const int m = quad[c], next = quad[(c + 1) % 4], f = quad[(c + 2) % 4],
                previous = quad[(c + 3) % 4];
      // f free: its sides in F are no curve's (the turn takes one of them away).
      if (!(kind(m) >= 0 && alongCurve(m, next) && alongCurve(m, previous)) ||
        kind(f) != PointConstraint::Free || !site.sparesAnEdge(f) || !straight(m, previous, next))
      {
        continue;
      }
      // Turning toward `next`: H = (f, next, h1, h2), the new quads (m, next, h1, h2) and
      // (h2, f, previous, m); toward `previous`: H = (previous, f, h1, h2), the new quads
      // (m, next, f, h1) and (h1, h2, previous, m).
      double best = -std::numeric_limits<double>::infinity();
      int bestAcross = -1;
      std::array<int, 4> bestF{}, bestH{};
      for (const bool towardNext : { true, false })
      {
        const int across = towardNext ? site.withSide(f, next) : site.withSide(previous, f);
        if (across < 0 || static_cast<size_t>(across) == q)
        {
          continue;
        }
        const auto& h = mesh.Quads[across];
        const int start =
          static_cast<int>(std::find(h.begin(), h.end(), towardNext ? f : previous) - h.begin());
        const int h1 = h[(start + 2) % 4], h2 = h[(start + 3) % 4];
        const int beyond = towardNext ? h1 : h2;   // the giving point's other neighbour in H
        const int diagonal = towardNext ? h2 : h1; // joins m in the new quads
        // The point giving up F keeps a quad past H on that side only where its side to `beyond`
        // is not along its curve (which a curve point there, or a straight corner at it
        // between m and `beyond`, the curve's end beyond it, would mean).
        const int giving = towardNext ? next : previous;
        if (kind(beyond) == kind(giving) || straight(giving, m, beyond) || touched[h1] ||
          touched[h2] || std::set<int>{ m, next, f, previous, h1, h2 }.size() != 6 ||
          site.adjacent(m, diagonal))
        {
          continue;
        }
        const std::array<int, 4> newF =
          towardNext ? std::array<int, 4>{ m, next, h1, h2 } : std::array<int, 4>{ m, next, f, h1 };
        const std::array<int, 4> newH = towardNext ? std::array<int, 4>{ h2, f, previous, m }
                                                   : std::array<int, 4>{ h1, h2, previous, m };
        const double worst =
          std::min(ownWorstCorner(mesh.Points, newF), ownWorstCorner(mesh.Points, newH));
        if (worst > best)
        {
          best = worst;
          bestAcross = across;
          bestF = newF;
          bestH = newH;
        }
      }
      if (bestAcross < 0)
      {
        continue;
      }
      for (const auto* changed : { &mesh.Quads[q], &mesh.Quads[bestAcross] })
      {
        for (int v : *changed)
        {
          touched[v] = 1;
        }
      }
      mesh.Quads[q] = bestF;
      mesh.Quads[bestAcross] = bestH;
      ++turned;
      break;
    }
  }
  return turned;
}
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
  result.Turned = result.Collapsed > 0 ? turnStraightCurveCorners(result) : 0;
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
  int collapsed = 0, turned = 0;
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
    turned += less.Turned;
    result = std::move(less);
    result.Collapsed = collapsed;
    result.Turned = turned;
  }
  if (collapsed == 0)
  {
    result = CollapsedQuadMesh();
  }
  return Status();
}

} // namespace tqm
