#include "AdaptiveResolution.h"

#include "QuadTemplates.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tqm
{

Status adaptiveResolution(const BaseDomain& domain,
  const TemplateArrangement& arrangement,
  int meanSegments,
  std::vector<int>& segments)
{
  segments.clear();
  if (meanSegments < 1)
  {
    return Status::Error("the resolution must be at least 1");
  }
  const int ne = static_cast<int>(domain.Edges.size());
  const int nt = static_cast<int>(domain.Triangles.size());
  std::vector<int> parent(ne);
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int e)
  {
    while (parent[e] != e)
    {
      e = parent[e] = parent[parent[e]];
    }
    return e;
  };
  const auto join = [&](int e, int f)
  { parent[std::max(root(e), root(f))] = std::min(root(e), root(f)); };
  std::vector<char> diagonal(ne, 0);
  for (int t = 0; t < nt; ++t)
  {
    const int u = arrangement.Partner[t];
    if (u > t)
    {
      const std::array<int, 4> q = pairQuad(domain.Triangles, t, u); // (a, d, b, c)
      join(domain.findEdge(q[0], q[1]), domain.findEdge(q[3], q[2]));
      join(domain.findEdge(q[0], q[3]), domain.findEdge(q[1], q[2]));
      diagonal[domain.findEdge(q[0], q[2])] = 1;
    }
  }
  double total = 0.0;
  int sides = 0;
  std::vector<double> classLength(ne, 0.0);
  std::vector<int> classSize(ne, 0);
  for (int e = 0; e < ne; ++e)
  {
    if (!diagonal[e])
    {
      total += domain.edgeLength(e);
      ++sides;
      classLength[root(e)] += domain.edgeLength(e);
      ++classSize[root(e)];
    }
  }
  const double mean = sides > 0 ? total / sides : 0.0;
  // Classes on the side of an unpaired triangle need even counts; the others any.
  std::vector<char> even(ne, 0);
  for (int t = 0; t < nt; ++t)
  {
    if (arrangement.Partner[t] < 0)
    {
      const auto& c = domain.Triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        even[root(domain.findEdge(c[k], c[(k + 1) % 3]))] = 1;
      }
    }
  }
  // A class's count: meanSegments times the square root of its mean length over the mean.
  std::vector<int> count(ne, 2); // per class root
  for (int e = 0; e < ne; ++e)
  {
    if (classSize[e] > 0 && mean > 0.0)
    {
      const double target = meanSegments * std::sqrt(classLength[e] / classSize[e] / mean);
      count[e] = even[e] ? std::max(2, 2 * static_cast<int>(std::lround(target / 2.0)))
                         : std::max(1, static_cast<int>(std::lround(target)));
    }
  }
  for (bool raised = true; raised;)
  {
    raised = false;
    for (int t = 0; t < nt; ++t)
    {
      if (arrangement.Partner[t] >= 0)
      {
        continue;
      }
      const auto& c = domain.Triangles[t];
      std::array<int, 3> side;
      for (int k = 0; k < 3; ++k)
      {
        side[k] = root(domain.findEdge(c[k], c[(k + 1) % 3]));
      }
      // Sides by count, shortest first (ties by class, so the order is fixed).
      std::sort(side.begin(),
        side.end(),
        [&](int x, int y) { return count[x] != count[y] ? count[x] < count[y] : x < y; });
      while (count[side[0]] + count[side[1]] <= count[side[2]])
      {
        count[side[0]] += 2;
        raised = true;
        if (count[side[0]] > count[side[1]])
        {
          std::swap(side[0], side[1]);
        }
      }
    }
  }
  segments.assign(ne, 0);
  for (int e = 0; e < ne; ++e)
  {
    segments[e] = count[root(e)];
  }
  for (int t = 0; t < nt; ++t)
  {
    const int u = arrangement.Partner[t];
    if (u > t)
    {
      const std::array<int, 4> q = pairQuad(domain.Triangles, t, u);
      segments[domain.findEdge(q[0], q[2])] =
        std::lcm(segments[domain.findEdge(q[0], q[1])], segments[domain.findEdge(q[0], q[3])]);
    }
  }
  return Status();
}

} // namespace tqm
