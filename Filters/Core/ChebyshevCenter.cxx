#include "ChebyshevCenter.h"

#include <Eigen/LU> // determinant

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
  // Feasibility is judged relative to the constraints' size (their offsets are lengths: a floor
  // of 1 would make the test depend on the model's units).
  double scale = 0.0;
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
        // n . x - t = -c for the three constraints, by Cramer's rule: t first, so that the
        // vertices no deeper than the best so far cost no more.
        const HalfPlane* h[3] = { &halfPlanes[i], &halfPlanes[j], &halfPlanes[k] };
        const auto det = [&](int column, const double* rhs)
        {
          Eigen::Matrix3d A;
          for (int r = 0; r < 3; ++r)
          {
            A.row(r) << h[r]->Normal.x(), h[r]->Normal.y(), -1.0;
            if (column >= 0)
            {
              A(r, column) = rhs[r];
            }
          }
          return A.determinant();
        };
        const double rhs[3] = { -h[0]->Offset, -h[1]->Offset, -h[2]->Offset };
        const double d = det(-1, rhs);
        // Rows of length at most sqrt(2) (unit normals): nearly equal normals meet far away.
        if (!(std::abs(d) > 1e-14))
        {
          continue;
        }
        const double t = det(2, rhs) / d;
        if (!(t > depth))
        {
          continue;
        }
        const Eigen::Vector2d x(det(0, rhs) / d, det(1, rhs) / d);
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
