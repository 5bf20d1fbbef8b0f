#include "CurveJunctions.h"

#include "ShortestEdgePath.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <sstream>

namespace tqm
{

namespace
{
/// Where the curves run: per vertex, the first open curve whose inside it is (-1 if none) and its
/// position there, the others whose inside it is too (where curves cross, which buildFeatureSet
/// cuts later), and whether it is on any curve at all.
struct CurveMap
{
  std::vector<int> InsideOf, At;
  std::map<int, std::vector<int>> AlsoInsideOf; ///< crossings only: few
  std::vector<char> OnCurve;

  bool inside(int v, int c) const
  {
    if (this->InsideOf[v] == c)
    {
      return true;
    }
    const auto also = this->AlsoInsideOf.find(v);
    return also != this->AlsoInsideOf.end() &&
      std::find(also->second.begin(), also->second.end(), c) != also->second.end();
  }

  CurveMap(int vertexCount, const std::vector<std::vector<int>>& paths)
    : InsideOf(vertexCount, -1)
    , At(vertexCount, -1)
    , OnCurve(vertexCount, 0)
  {
    for (size_t c = 0; c < paths.size(); ++c)
    {
      const std::vector<int>& p = paths[c];
      const bool closed = p.front() == p.back();
      for (size_t k = 0; k < p.size(); ++k)
      {
        this->OnCurve[p[k]] = 1;
        if (!closed && k > 0 && k + 1 < p.size() && this->InsideOf[p[k]] >= 0)
        {
          this->AlsoInsideOf[p[k]].push_back(static_cast<int>(c));
        }
        else if (!closed && k > 0 && k + 1 < p.size())
        {
          this->InsideOf[p[k]] = static_cast<int>(c);
          this->At[p[k]] = static_cast<int>(k);
        }
      }
    }
  }
};

/// The join of end e: the curve, the vertex inside it, and the path there from e.
struct Join
{
  int Curve = -1;
  int Vertex = -1;
  double Gap = std::numeric_limits<double>::infinity();
  std::vector<int> Path;
};

/// Dijkstra's arrays, kept from search to search: each search touches a few vertices around its
/// end and resets only those.
struct SearchSpace
{
  std::vector<double> Distance;
  std::vector<int> Previous;
  std::vector<int> Touched;

  explicit SearchSpace(int vertexCount)
    : Distance(vertexCount, std::numeric_limits<double>::infinity())
    , Previous(vertexCount, -1)
  {
  }
  void reach(int v, double d, int from)
  {
    if (std::isinf(this->Distance[v])) // first reached
    {
      this->Touched.push_back(v);
    }
    this->Distance[v] = d;
    this->Previous[v] = from;
  }
  void reset()
  {
    for (int v : this->Touched)
    {
      this->Distance[v] = std::numeric_limits<double>::infinity();
      this->Previous[v] = -1;
    }
    this->Touched.clear();
  }
};

/// The nearest vertex inside a curve not through e that a path of free vertices (on no curve and
/// not `fixed`) reaches within `radius` (Dijkstra by length; ties to the smaller vertex).
Join nearestJoin(const SurfaceMesh& mesh,
  const std::vector<std::vector<int>>& paths,
  const CurveMap& curves,
  const std::vector<char>& fixed,
  int e,
  double radius,
  SearchSpace& space)
{
  const Eigen::MatrixX3d& V = mesh.positions();
  // Curve c passes through e where e ends it or lies inside it.
  const auto through = [&](int c)
  { return paths[c].front() == e || paths[c].back() == e || curves.inside(e, c); };
  std::vector<double>& distance = space.Distance;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  space.reach(e, 0.0, -1);
  queue.emplace(0.0, e);
  Join best;
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v] || d > best.Gap)
    {
      continue;
    }
    const int c = v == e ? -1 : curves.InsideOf[v];
    if (v != e)
    {
      if (c >= 0 && !through(c))
      {
        if (d < best.Gap || (d == best.Gap && v < best.Vertex))
        {
          best.Curve = c;
          best.Vertex = v;
          best.Gap = d;
        }
        continue; // a target: not a way through
      }
      if (fixed[v] || curves.OnCurve[v])
      {
        continue;
      }
    }
    for (const int* u = mesh.neighborsBegin(v); u != mesh.neighborsEnd(v); ++u)
    {
      const double du = d + (V.row(*u) - V.row(v)).norm();
      if (du <= radius && du < distance[*u])
      {
        space.reach(*u, du, v);
        queue.emplace(du, *u);
      }
    }
  }
  for (int v = best.Vertex; v >= 0; v = space.Previous[v])
  {
    best.Path.push_back(v);
  }
  std::reverse(best.Path.begin(), best.Path.end());
  space.reset();
  return best;
}
} // namespace

void joinCurveEnds(const SurfaceMesh& mesh, FeatureInput& input, std::vector<std::string>& notes)
{
  const int n = mesh.vertexCount();
  const Eigen::MatrixX3d& V = mesh.positions();
  std::vector<std::vector<int>> paths(input.Curves.size());
  for (size_t c = 0; c < paths.size(); ++c)
  {
    for (int v : input.Curves[c])
    {
      if (v < 0 || v >= n)
      {
        return; // buildFeatureSet names the bad vertex
      }
    }
    if (!curvePath(mesh, input.Curves[c], "curve", paths[c]))
    {
      return; // and the bad curve
    }
  }
  // The way from an end to a curve crosses no feature and no boundary.
  std::vector<char> fixed(n, 0);
  for (int s : input.Sites)
  {
    if (s >= 0 && s < n)
    {
      fixed[s] = 1;
    }
  }
  for (const auto& loop : mesh.boundaryLoops())
  {
    for (int v : loop)
    {
      fixed[v] = 1;
    }
  }
  std::set<int> ends;
  for (const std::vector<int>& p : paths)
  {
    if (p.front() != p.back())
    {
      ends.insert(p.front());
      ends.insert(p.back());
    }
  }
  // Where the curves run, made again after each join (joins are few).
  CurveMap curves(n, paths);
  SearchSpace space(n);
  const size_t given = paths.size();
  for (int e : ends)
  {
    double edges = 0.0;
    for (const int* u = mesh.neighborsBegin(e); u != mesh.neighborsEnd(e); ++u)
    {
      edges += (V.row(*u) - V.row(e)).norm();
    }
    const int degree = static_cast<int>(mesh.neighborsEnd(e) - mesh.neighborsBegin(e));
    if (degree == 0)
    {
      continue;
    }
    const Join join = nearestJoin(mesh, paths, curves, fixed, e, 3.0 * edges / degree, space);
    if (join.Curve < 0)
    {
      continue;
    }
    const std::vector<int>& target = paths[join.Curve];
    const auto at = target.begin() + curves.At[join.Vertex];
    std::vector<int> first(target.begin(), at + 1), second(at, target.end());
    if (pathLength(mesh, first) < 4.0 * join.Gap || pathLength(mesh, second) < 4.0 * join.Gap)
    {
      continue;
    }
    paths[join.Curve] = std::move(first);
    paths.push_back(std::move(second));
    paths.push_back(join.Path);
    std::ostringstream note;
    note << "a curve ends at vertex " << e << ", " << join.Gap << " from curve " << join.Curve
         << ": that curve is cut at vertex " << join.Vertex << " (its second part is curve "
         << paths.size() - 2 << ") and joined to the end by curve " << paths.size() - 1 << " ("
         << join.Path.size() - 1 << " edges)";
    notes.push_back(note.str());
    curves = CurveMap(n, paths);
  }
  if (paths.size() > given)
  {
    input.Curves = paths;
  }
}

} // namespace tqm
