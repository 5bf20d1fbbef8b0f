#include "QuadCorners.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tqm
{

namespace
{
/// The scaled Jacobian of a corner with sides e1 (to the next point) and e2 (to the previous one)
/// of lengths l1 and l2.
double scaledJacobian(const Eigen::Vector3d& e1,
  double l1,
  const Eigen::Vector3d& e2,
  double l2,
  const Eigen::Vector3d& n)
{
  const double lengths = l1 * l2;
  return lengths > 0.0 ? e1.cross(e2).dot(n) / lengths : 0.0;
}
} // namespace

Eigen::Vector3d quadVectorArea(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad)
{
  return (points[quad[2]] - points[quad[0]]).cross(points[quad[3]] - points[quad[1]]);
}

double cornerScaledJacobian(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad,
  int c,
  const Eigen::Vector3d& n)
{
  const Eigen::Vector3d& p = points[quad[c]];
  const Eigen::Vector3d e1 = points[quad[(c + 1) % 4]] - p;
  const Eigen::Vector3d e2 = points[quad[(c + 3) % 4]] - p;
  return scaledJacobian(e1, e1.norm(), e2, e2.norm(), n);
}

double worstCornerAgainst(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad,
  const Eigen::Vector3d& n)
{
  // Each side's vector and length found once: the corner at c has sides E_c and -E_(c-1).
  std::array<Eigen::Vector3d, 4> side;
  std::array<double, 4> length;
  for (int c = 0; c < 4; ++c)
  {
    side[c] = points[quad[(c + 1) % 4]] - points[quad[c]];
    length[c] = side[c].norm();
  }
  double worst = 1.0;
  for (int c = 0; c < 4; ++c)
  {
    const int previous = (c + 3) % 4;
    worst =
      std::min(worst, scaledJacobian(side[c], length[c], -side[previous], length[previous], n));
  }
  return worst;
}

double ownWorstCorner(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad,
  const Eigen::Vector3d& own)
{
  return own.norm() > 0.0 ? worstCornerAgainst(points, quad, own.normalized()) : 0.0;
}

double ownWorstCorner(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& quad)
{
  return ownWorstCorner(points, quad, quadVectorArea(points, quad));
}

double edgeRatio(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& quad)
{
  double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    const double length = (points[quad[(c + 1) % 4]] - points[quad[c]]).norm();
    shortest = std::min(shortest, length);
    longest = std::max(longest, length);
  }
  return longest > 0.0 ? shortest / longest : 0.0;
}

double meanEdgeLength(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads)
{
  double sum = 0.0;
  for (const auto& q : quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      sum += (points[q[(c + 1) % 4]] - points[q[c]]).norm();
    }
  }
  return quads.empty() ? 1.0 : sum / (4.0 * static_cast<double>(quads.size()));
}

double quadBend(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& quad)
{
  double least = std::numeric_limits<double>::infinity();
  for (int d = 0; d < 2; ++d)
  {
    // The split along the diagonal from corner d: triangles (d, d+1, d+2) and (d, d+2, d+3).
    const Eigen::Vector3d& a = points[quad[d]];
    const Eigen::Vector3d diagonal = points[quad[d + 2]] - a;
    const Eigen::Vector3d first = (points[quad[d + 1]] - a).cross(diagonal);
    const Eigen::Vector3d second = diagonal.cross(points[quad[(d + 3) % 4]] - a);
    if (first.norm() > 0.0 && second.norm() > 0.0)
    {
      // atan2 of the sine and cosine: accurate near 0 and 180 degrees, where acos is not.
      least = std::min(least, std::atan2(first.cross(second).norm(), first.dot(second)));
    }
  }
  return std::isfinite(least) ? least * 180.0 / 3.14159265358979323846 : 0.0;
}

} // namespace tqm
