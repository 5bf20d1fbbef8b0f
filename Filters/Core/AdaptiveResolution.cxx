#include "AdaptiveResolution.h"

#include "QuadTemplates.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <string>

namespace tqm
{

namespace
{
/// Per edge of T, its segments: every class (edges tied by pairs' quads) gets `target` of its mean
/// length relative to the mean edge length, rounded (to even at an unpaired triangle), then
/// unpaired triangles that do not fit are raised, and pairs' diagonals get the common multiple.
Status countsByClass(const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::array<int, 2>>& edges,
  const std::vector<double>& edgeLength,
  const std::vector<int>& partner,
  int meanSegments,
  const std::function<double(double)>& target,
  std::vector<int>& segments)
{
  segments.clear();
  const int ne = static_cast<int>(edges.size());
  const int nt = static_cast<int>(triangles.size());
  if (meanSegments < 1)
  {
    return Status::Error("the resolution must be at least 1");
  }
  if (static_cast<int>(edgeLength.size()) != ne || static_cast<int>(partner.size()) != nt)
  {
    return Status::Error("edge lengths and partners are needed for every edge and triangle of T");
  }
  std::map<std::pair<int, int>, int> edgeIndex;
  for (int e = 0; e < ne; ++e)
  {
    edgeIndex[std::minmax(edges[e][0], edges[e][1])] = e;
  }
  const auto edgeOf = [&](int a, int b)
  {
    const auto it = edgeIndex.find(std::minmax(a, b));
    return it == edgeIndex.end() ? -1 : it->second;
  };
  // Per triangle, its sides; per pair (first triangle), its quad's sides a-d, a-c, d-b, c-b and
  // its diagonal a-b.
  std::vector<std::array<int, 3>> sides(nt);
  std::map<int, std::array<int, 5>> pairs;
  for (int t = 0; t < nt; ++t)
  {
    const auto& c = triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      sides[t][k] = edgeOf(c[k], c[(k + 1) % 3]);
      if (sides[t][k] < 0)
      {
        return Status::Error("side " + std::to_string(k) + " of triangle " + std::to_string(t) +
          " of T is no edge of T");
      }
    }
    const int u = partner[t];
    if (u > t && u < nt)
    {
      const std::array<int, 4> q = pairQuad(triangles, t, u); // (a, d, b, c)
      if (q[0] < 0 || partner[u] != t)
      {
        return Status::Error("triangles " + std::to_string(t) + " and " + std::to_string(u) +
          " of T are paired but share no edge");
      }
      pairs[t] = { edgeOf(q[0], q[1]),
        edgeOf(q[0], q[3]),
        edgeOf(q[1], q[2]),
        edgeOf(q[3], q[2]),
        edgeOf(q[0], q[2]) };
    }
  }

  // Classes: edges joined by the opposite sides of pairs' quads.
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
  {
    const int re = root(e), rf = root(f);
    parent[std::max(re, rf)] = std::min(re, rf);
  };
  std::vector<char> diagonal(ne, 0);
  for (const auto& [t, q] : pairs)
  {
    join(q[0], q[3]); // a-d and c-b
    join(q[1], q[2]); // a-c and d-b
    diagonal[q[4]] = 1;
  }
  double total = 0.0;
  int counted = 0;
  std::vector<double> classLength(ne, 0.0);
  std::vector<int> classSize(ne, 0);
  for (int e = 0; e < ne; ++e)
  {
    if (!diagonal[e])
    {
      total += edgeLength[e];
      ++counted;
      classLength[root(e)] += edgeLength[e];
      ++classSize[root(e)];
    }
  }
  const double mean = counted > 0 ? total / counted : 0.0;
  // Classes on the side of an unpaired triangle need even counts; the others any.
  std::vector<char> even(ne, 0);
  for (int t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3 && partner[t] < 0; ++k)
    {
      even[root(sides[t][k])] = 1;
    }
  }
  std::vector<int> count(ne, 2); // per class root
  for (int e = 0; e < ne; ++e)
  {
    if (classSize[e] > 0)
    {
      // Edges of no length at all (a T that cannot be meshed anyway): every class as the mean.
      const double wanted = target(mean > 0.0 ? classLength[e] / classSize[e] / mean : 1.0);
      count[e] = even[e] ? std::max(2, 2 * static_cast<int>(std::lround(wanted / 2.0)))
                         : std::max(1, static_cast<int>(std::lround(wanted)));
    }
  }
  for (bool raised = true; raised;)
  {
    raised = false;
    for (int t = 0; t < nt; ++t)
    {
      if (partner[t] >= 0)
      {
        continue;
      }
      std::array<int, 3> side{ root(sides[t][0]), root(sides[t][1]), root(sides[t][2]) };
      // Shortest first (ties by class, so the order is fixed).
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
  for (const auto& [t, q] : pairs)
  {
    segments[q[4]] = std::lcm(segments[q[0]], segments[q[1]]);
  }
  return Status();
}
} // namespace

Status adaptiveResolution(const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::array<int, 2>>& edges,
  const std::vector<double>& edgeLength,
  const std::vector<int>& partner,
  int meanSegments,
  std::vector<int>& segments)
{
  return countsByClass(
    triangles,
    edges,
    edgeLength,
    partner,
    meanSegments,
    [&](double relative) { return meanSegments * std::sqrt(relative); },
    segments);
}

Status shortEdgeResolution(const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::array<int, 2>>& edges,
  const std::vector<double>& edgeLength,
  const std::vector<int>& partner,
  int resolution,
  double shortRatio,
  std::vector<int>& segments)
{
  segments.clear();
  if (!(shortRatio >= 0.0 && shortRatio <= 1.0))
  {
    return Status::Error("the short edge ratio must be in [0, 1]");
  }
  if (Status st = checkUniformResolution(partner, resolution); !st)
  {
    return st;
  }
  // Classes at or above the ratio get the resolution exactly (even where it must be: checked).
  return countsByClass(
    triangles,
    edges,
    edgeLength,
    partner,
    resolution,
    [&](double relative)
    { return relative >= shortRatio ? resolution : resolution * std::sqrt(relative / shortRatio); },
    segments);
}

} // namespace tqm
