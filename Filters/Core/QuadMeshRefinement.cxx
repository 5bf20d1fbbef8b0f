#include "QuadMeshRefinement.h"

#include "EdgeKey.h"
#include "SurfaceProjector.h"

#include <unordered_map>

namespace tqm
{

namespace
{
/// The curve the edge between points a and b runs along, or -1: both slide on curve c, or one
/// does and the other is where c ends.
int edgeCurve(const std::vector<Eigen::Vector3d>& points,
  const std::vector<PointConstraint>& constraints,
  const std::vector<std::vector<Eigen::Vector3d>>& polylines,
  int a,
  int b)
{
  const int ka = constraints[a].Kind, kb = constraints[b].Kind;
  if (ka >= 0 && kb >= 0)
  {
    return ka == kb ? ka : -1;
  }
  if (ka < 0 && kb < 0)
  {
    return -1;
  }
  const int c = std::max(ka, kb);
  const Eigen::Vector3d& end = points[ka >= 0 ? b : a];
  const double tolerance = 1e-9 * (points[a] - points[b]).norm();
  const auto& line = polylines[c];
  return (end - line.front()).norm() <= tolerance || (end - line.back()).norm() <= tolerance ? c
                                                                                             : -1;
}

/// Where the bilinear map of quad q puts (u, v).
Eigen::Vector3d bilinear(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& q,
  double u,
  double v)
{
  return (1.0 - u) * (1.0 - v) * points[q[0]] + u * (1.0 - v) * points[q[1]] +
    u * v * points[q[2]] + (1.0 - u) * v * points[q[3]];
}

/// The k - 1 points splitting the edge from a to b along curve `line` (both on it) into k: the
/// curve's closest points to the chord's, near a; but where two of them, or one and an end, are
/// closer than a tenth of an even share of the chord, spread by arc length along the curve
/// between the ends instead (where the curve bends away from the chord at an end, the closest
/// points pile up on it: rocker-arm-sharp40 at resolution 32 split 8 had three on a curve's end,
/// quads with a side of no length). Not everywhere by arc length: where smoothing left a curve
/// edge across a stretch much longer than the chord, its points are better near the chord
/// (rocker-arm-sharp40 at 32 split 4 had an inverted quad so).
std::vector<Eigen::Vector3d> pointsOnCurveEdge(const std::vector<Eigen::Vector3d>& line,
  const Eigen::Vector3d& a,
  const Eigen::Vector3d& b,
  int k)
{
  std::vector<Eigen::Vector3d> placed;
  const double gap = 0.1 * (b - a).norm() / k;
  bool piled = false;
  for (int s = 1; s < k; ++s)
  {
    const double t = static_cast<double>(s) / k;
    const Eigen::Vector3d x = (1.0 - t) * a + t * b;
    placed.push_back(closestPointOnPolylineNear(line, a, x, 4.0 * (x - a).norm()));
    piled = piled || (placed.back() - (s > 1 ? placed[s - 2] : a)).norm() < gap;
  }
  piled = piled || (b - placed.back()).norm() < gap;
  for (int s = 1; s < k && piled; ++s)
  {
    placed[s - 1] = pointAlongPolyline(line, a, b, static_cast<double>(s) / k);
  }
  return placed;
}

/// The k - 1 points splitting the edge from a to b into k, projected onto the surface.
std::vector<Eigen::Vector3d> pointsOnSurfaceEdge(const SurfaceProjection& project,
  const Eigen::Vector3d& a,
  const Eigen::Vector3d& b,
  int k)
{
  std::vector<Eigen::Vector3d> placed;
  for (int s = 1; s < k; ++s)
  {
    const double t = static_cast<double>(s) / k;
    int face = -1;
    Eigen::Vector3d normal;
    placed.push_back(project((1.0 - t) * a + t * b, face, normal));
  }
  return placed;
}
} // namespace

Status refineQuadMesh(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<PointConstraint>& constraints,
  const std::vector<std::vector<Eigen::Vector3d>>& polylines,
  const SurfaceProjection& project,
  int k,
  RefinedQuadMesh& refined)
{
  refined = RefinedQuadMesh();
  if (k < 1)
  {
    return Status::Error("a quad is split into k x k quads with k >= 1");
  }
  if (constraints.size() != points.size())
  {
    return Status::Error("one constraint per point is needed");
  }
  for (const PointConstraint& c : constraints)
  {
    if (c.Kind >= static_cast<int>(polylines.size()))
    {
      return Status::Error("a constraint names a polyline that does not exist");
    }
  }
  refined.Points = points;
  refined.Constraints = constraints;
  refined.ParentQuad.assign(points.size(), -1);
  refined.ParentCoordinates.assign(points.size(), Eigen::Vector2d::Zero());
  const auto addPoint = [&](const Eigen::Vector3d& x, int kind, int q, double u, double v)
  {
    refined.Points.push_back(x);
    refined.Constraints.push_back(PointConstraint{ kind });
    refined.ParentQuad.push_back(q);
    refined.ParentCoordinates.emplace_back(u, v);
  };
  const int n = static_cast<int>(points.size());
  for (size_t q = 0; q < quads.size(); ++q)
  {
    for (int v : quads[q])
    {
      if (v < 0 || v >= n)
      {
        return Status::Error("quad " + std::to_string(q) + " has a corner that is no point");
      }
    }
  }
  constexpr std::array<std::array<double, 2>, 4> cornerUV{
    { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } }
  };
  // Every edge's k - 1 new points, from its smaller end to its larger, made where the edge first
  // appears (so their order follows the quads', whatever the hash table's).
  std::unordered_map<std::uint64_t, int> firstOnEdge;
  for (size_t q = 0; q < quads.size(); ++q)
  {
    for (int c = 0; c < 4 && k > 1; ++c)
    {
      const int a = quads[q][c], b = quads[q][(c + 1) % 4];
      const auto [it, fresh] =
        firstOnEdge.emplace(edgeKey(a, b), static_cast<int>(refined.Points.size()));
      if (!fresh)
      {
        continue;
      }
      const int lo = std::min(a, b), hi = std::max(a, b);
      const int curve = edgeCurve(points, constraints, polylines, lo, hi);
      const std::vector<Eigen::Vector3d> placed = curve >= 0
        ? pointsOnCurveEdge(polylines[curve], points[lo], points[hi], k)
        : pointsOnSurfaceEdge(project, points[lo], points[hi], k);
      for (int s = 1; s < k; ++s)
      {
        const double t = static_cast<double>(s) / k;
        // The quad's own coordinates of the point: along side c from corner c.
        const double along = lo == a ? t : 1.0 - t;
        const auto& from = cornerUV[c];
        const auto& to = cornerUV[(c + 1) % 4];
        addPoint(placed[s - 1],
          curve >= 0 ? curve : PointConstraint::Free,
          static_cast<int>(q),
          from[0] + along * (to[0] - from[0]),
          from[1] + along * (to[1] - from[1]));
      }
    }
  }
  refined.Quads.reserve(quads.size() * k * k);
  std::vector<int> grid((k + 1) * (k + 1));
  for (size_t q = 0; q < quads.size(); ++q)
  {
    const auto& quad = quads[q];
    const auto at = [&](int i, int j) -> int& { return grid[j * (k + 1) + i]; };
    at(0, 0) = quad[0];
    at(k, 0) = quad[1];
    at(k, k) = quad[2];
    at(0, k) = quad[3];
    // Side c runs from corner c to c + 1: step s of it is grid cell side(c, s).
    const std::array<std::array<int, 4>, 4> side{
      { { 0, 0, 1, 0 }, { k, 0, 0, 1 }, { k, k, -1, 0 }, { 0, k, 0, -1 } }
    };
    for (int c = 0; c < 4; ++c)
    {
      const int a = quad[c], b = quad[(c + 1) % 4];
      const auto edge = firstOnEdge.find(edgeKey(a, b));
      const int first = edge == firstOnEdge.end() ? -1 : edge->second; // none when k is 1
      for (int s = 1; s < k; ++s)
      {
        at(side[c][0] + s * side[c][2], side[c][1] + s * side[c][3]) =
          first + (a < b ? s - 1 : k - s - 1);
      }
    }
    for (int j = 1; j < k; ++j)
    {
      for (int i = 1; i < k; ++i)
      {
        const double u = static_cast<double>(i) / k, v = static_cast<double>(j) / k;
        int face = -1;
        Eigen::Vector3d normal;
        at(i, j) = static_cast<int>(refined.Points.size());
        addPoint(project(bilinear(points, quad, u, v), face, normal),
          PointConstraint::Free,
          static_cast<int>(q),
          u,
          v);
      }
    }
    for (int j = 0; j < k; ++j)
    {
      for (int i = 0; i < k; ++i)
      {
        refined.Quads.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) });
      }
    }
  }
  return Status();
}

} // namespace tqm
