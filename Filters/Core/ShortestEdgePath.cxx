#include "ShortestEdgePath.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>

namespace tqm
{

bool shortestEdgePath(const SurfaceMesh& mesh, int source, int target, std::vector<int>& path)
{
  path.clear();
  if (source == target)
  {
    path.push_back(source);
    return true;
  }
  // Sparse bookkeeping: curve hops are short, so only the visited region is touched.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::unordered_map<int, std::pair<double, int>> best; // vertex -> (distance, predecessor)
  const Eigen::MatrixX3d& V = mesh.positions();
  best[source] = { 0.0, -1 };
  queue.push({ 0.0, source });
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > best[v].first)
    {
      continue;
    }
    if (v == target)
    {
      for (int u = target; u >= 0; u = best[u].second)
      {
        path.push_back(u);
      }
      std::reverse(path.begin(), path.end());
      return true;
    }
    for (const int* n = mesh.neighborsBegin(v); n != mesh.neighborsEnd(v); ++n)
    {
      const double nd = d + (V.row(*n) - V.row(v)).norm();
      auto it = best.find(*n);
      if (it == best.end() || nd < it->second.first)
      {
        best[*n] = { nd, v };
        queue.push({ nd, *n });
      }
    }
  }
  return false;
}

double pathLength(const SurfaceMesh& mesh, const std::vector<int>& path)
{
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
  {
    length += (mesh.positions().row(path[i]) - mesh.positions().row(path[i - 1])).norm();
  }
  return length;
}

} // namespace tqm
