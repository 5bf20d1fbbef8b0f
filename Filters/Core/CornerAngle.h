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

/// How cornerAngle(p, q, r) changes with q: minus the unit direction, normal to q - p in the
/// corner's plane, toward r, over |q - p| (with r, swap q and r; with p, minus both). Zero where
/// the corner is flat or a side has no length.
inline Eigen::Vector3d cornerAngleGradient(const Eigen::Vector3d& p,
  const Eigen::Vector3d& q,
  const Eigen::Vector3d& r)
{
  const Eigen::Vector3d u = q - p, v = r - p;
  const double squared = u.squaredNorm();
  if (!(squared > 0.0))
  {
    return Eigen::Vector3d::Zero();
  }
  const Eigen::Vector3d across = v - (v.dot(u) / squared) * u; // v's part normal to u
  const double length = across.norm();
  if (!(length > 1e-12 * v.norm()))
  {
    return Eigen::Vector3d::Zero();
  }
  return -across / (length * std::sqrt(squared));
}

} // namespace tqm

#endif
