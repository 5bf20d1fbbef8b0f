// CornerAngle: the angle of a corner of a polygon in space, the one measure every stage uses for
// corners (patch corners in stages 2 and 3, quad corners in the statistics).
#ifndef tqm_CornerAngle_h
#define tqm_CornerAngle_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace tqm
{

/// The angle at p between the directions to q and r, in [0, pi] radians: atan2 of the sine and
/// cosine parts, accurate near 0 and pi where acos of the normalized dot product is not.
inline double cornerAngle(const Eigen::Vector3d& p,
  const Eigen::Vector3d& q,
  const Eigen::Vector3d& r)
{
  const Eigen::Vector3d u = q - p, v = r - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

} // namespace tqm

#endif
