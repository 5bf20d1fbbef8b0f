#include "QuadDoublets.h"

#include <algorithm>
#include <cstdint>
#include <set>

namespace tqm
{

namespace
{
/// Per point: on an edge that only one quad uses.
std::vector<char> boundaryPoints(const QuadMesh& mesh)
{
  std::vector<std::uint64_t> edges;
  edges.reserve(4 * mesh.Quads.size());
  for (const auto& q : mesh.Quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int a = std::min(q[c], q[(c + 1) % 4]), b = std::max(q[c], q[(c + 1) % 4]);
      edges.push_back((static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b));
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<char> boundary(mesh.Points.size(), 0);
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    if (j - i == 1)
    {
      boundary[edges[i] >> 32] = boundary[edges[i] & 0xffffffffu] = 1;
    }
    i = j;
  }
  return boundary;
}

/// Drops the entries marked dead, keeping the order of the rest.
template<class T>
void dropDead(std::vector<T>& values, const std::vector<char>& dead)
{
  size_t kept = 0;
  for (size_t k = 0; k < values.size(); ++k)
  {
    if (!dead[k])
    {
      values[kept++] = values[k];
    }
  }
  values.resize(kept);
}

/// Drops the points and quads marked dead, and renumbers the quads' corners.
void compact(QuadMesh& mesh, const std::vector<char>& deadPoint, const std::vector<char>& deadQuad)
{
  std::vector<int> index(mesh.Points.size(), -1);
  for (size_t v = 0, kept = 0; v < mesh.Points.size(); ++v)
  {
    index[v] = deadPoint[v] ? -1 : static_cast<int>(kept++);
  }
  dropDead(mesh.Points, deadPoint);
  dropDead(mesh.PointCurve, deadPoint);
  dropDead(mesh.PointBaseVertex, deadPoint);
  dropDead(mesh.Quads, deadQuad);
  dropDead(mesh.QuadTriangle, deadQuad);
  dropDead(mesh.QuadTemplateType, deadQuad);
  dropDead(mesh.QuadTemplate, deadQuad);
  for (auto& quad : mesh.Quads)
  {
    for (int& v : quad)
    {
      v = index[v];
    }
  }
}

int cornerOf(const std::array<int, 4>& quad, int v)
{
  const auto it = std::find(quad.begin(), quad.end(), v);
  return it == quad.end() ? -1 : static_cast<int>(it - quad.begin());
}
} // namespace

int removeDoublets(QuadMesh& mesh, const std::vector<char>& held)
{
  const int n = static_cast<int>(mesh.Points.size());
  const std::vector<char> boundary = boundaryPoints(mesh);
  std::vector<std::vector<int>> pointQuads(n);
  for (size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    for (int v : mesh.Quads[q])
    {
      pointQuads[v].push_back(static_cast<int>(q));
    }
  }
  const auto free = [&](int v)
  { return !boundary[v] && !(static_cast<size_t>(v) < held.size() && held[v]); };
  std::set<int> candidates;
  for (int v = 0; v < n; ++v)
  {
    if (pointQuads[v].size() == 2 && free(v))
    {
      candidates.insert(v);
    }
  }
  std::vector<char> deadPoint(n, 0), deadQuad(mesh.Quads.size(), 0);
  int dropped = 0;
  while (!candidates.empty())
  {
    const int v = *candidates.begin();
    candidates.erase(candidates.begin());
    if (pointQuads[v].size() != 2)
    {
      continue;
    }
    // First quad (v, a, b, c); the second must run (v, c, d, a), the same way round.
    const int q1 = pointQuads[v][0], q2 = pointQuads[v][1];
    const auto& first = mesh.Quads[q1];
    const auto& second = mesh.Quads[q2];
    const int i = cornerOf(first, v), j = cornerOf(second, v);
    const int a = first[(i + 1) % 4], b = first[(i + 2) % 4], c = first[(i + 3) % 4];
    const int d = second[(j + 2) % 4];
    if (second[(j + 1) % 4] != c || second[(j + 3) % 4] != a || d == b)
    {
      continue;
    }
    mesh.Quads[q1] = { a, b, c, d };
    deadQuad[q2] = 1;
    deadPoint[v] = 1;
    ++dropped;
    pointQuads[v].clear();
    for (int w : { a, c, d })
    {
      auto& quads = pointQuads[w];
      quads.erase(std::find(quads.begin(), quads.end(), q2));
    }
    pointQuads[d].push_back(q1);
    for (int w : { a, c })
    {
      if (pointQuads[w].size() == 2 && free(w))
      {
        candidates.insert(w);
      }
    }
  }
  if (dropped > 0)
  {
    compact(mesh, deadPoint, deadQuad);
  }
  return dropped;
}

} // namespace tqm
