#include "SampleThinning.h"

#include "GridKey.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace tqm
{

std::vector<Eigen::Vector3d> onePerCell(const std::vector<Eigen::Vector3d>& points, double spacing)
{
  if (!(spacing > 0.0) || points.empty())
  {
    return points;
  }
  Eigen::Vector3d low = points.front(), high = low;
  for (const Eigen::Vector3d& p : points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  // At most 2^21 - 1 cells along the box's longest side (a finer spacing is coarsened to that),
  // so that no two cells share a key.
  constexpr int MaxCell = (1 << 21) - 1;
  const double size = std::max(spacing, (high - low).maxCoeff() / static_cast<double>(MaxCell));
  std::vector<std::pair<std::int64_t, int>> keyed(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    const Eigen::Array3d cell =
      ((points[i] - low) / size).array().floor().min(static_cast<double>(MaxCell));
    keyed[i] = {
      gridKey(static_cast<int>(cell.x()), static_cast<int>(cell.y()), static_cast<int>(cell.z())),
      static_cast<int>(i)
    };
  }
  // In key order, a cell's points stay in index order: its first is its lowest.
  sortByKey(keyed);
  std::vector<int> kept;
  for (size_t i = 0; i < keyed.size(); ++i)
  {
    if (i == 0 || keyed[i].first != keyed[i - 1].first)
    {
      kept.push_back(keyed[i].second);
    }
  }
  std::sort(kept.begin(), kept.end());
  std::vector<Eigen::Vector3d> thinned;
  thinned.reserve(kept.size());
  for (int i : kept)
  {
    thinned.push_back(points[i]);
  }
  return thinned;
}

} // namespace tqm
