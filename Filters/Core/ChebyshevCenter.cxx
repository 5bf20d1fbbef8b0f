#include "ChebyshevCenter.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tqm
{

bool chebyshevCenter(const std::vector<HalfPlane>& halfPlanes,
  Eigen::Vector2d& center,
  double& depth)
{
  const size_t m = halfPlanes.size();
  depth = -std::numeric_limits<double>::infinity();
  // Feasibility is judged relative to the constraints' size.
  double scale = 1.0;
  for (const HalfPlane& h : halfPlanes)
  {
    scale = std::max(scale, std::abs(h.Offset));
  }
  bool found = false;
  for (size_t i = 0; i < m; ++i)
  {
    for (size_t j = i + 1; j < m; ++j)
    {
      for (size_t k = j + 1; k < m; ++k)
      {
        // n . x - t = -c for the three constraints.
        Eigen::Matrix3d A;
        Eigen::Vector3d b;
        const size_t rows[3] = { i, j, k };
        for (int r = 0; r < 3; ++r)
        {
          const HalfPlane& h = halfPlanes[rows[r]];
          A.row(r) << h.Normal.x(), h.Normal.y(), -1.0;
          b(r) = -h.Offset;
        }
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
        if (!lu.isInvertible())
        {
          continue;
        }
        const Eigen::Vector3d solution = lu.solve(b);
        const Eigen::Vector2d x = solution.head<2>();
        const double t = solution(2);
        if (!(t > depth))
        {
          continue;
        }
        bool feasible = true;
        for (size_t l = 0; l < m && feasible; ++l)
        {
          feasible =
            halfPlanes[l].Normal.dot(x) + halfPlanes[l].Offset >= t - 1e-12 * (scale + std::abs(t));
        }
        if (feasible)
        {
          center = x;
          depth = t;
          found = true;
        }
      }
    }
  }
  return found;
}

} // namespace tqm
