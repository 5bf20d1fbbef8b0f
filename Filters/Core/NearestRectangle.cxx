#include "NearestRectangle.h"

#include "TangentFrame.h"

#include <Eigen/Geometry>

#include <cmath>

namespace tqm
{

std::array<Eigen::Vector3d, 4> nearestRectangle(const std::array<Eigen::Vector3d, 4>& corners,
  const Eigen::Vector3d& n)
{
  const Eigen::Vector3d center = (corners[0] + corners[1] + corners[2] + corners[3]) / 4.0;
  const Eigen::Matrix<double, 3, 2> frame = tangentFrame(n);
  const Eigen::Vector2d eu =
    frame.transpose() * (corners[1] + corners[2] - corners[0] - corners[3]) / 4.0;
  const Eigen::Vector2d ev =
    frame.transpose() * (corners[2] + corners[3] - corners[0] - corners[1]) / 4.0;
  // (ev . (n x r)) = (w . r) with w = ev turned by -90 degrees about n.
  const Eigen::Vector2d w(ev.y(), -ev.x());
  // The top eigenvector of m = eu eu^T + w w^T is at half the angle of (m00 - m11, 2 m01); its
  // sign does not matter, (eu . r) r and (ev . s) s do not change with it.
  const double difference = eu.x() * eu.x() - eu.y() * eu.y() + w.x() * w.x() - w.y() * w.y();
  const double offDiagonal = eu.x() * eu.y() + w.x() * w.y();
  const double angle = 0.5 * std::atan2(2.0 * offDiagonal, difference);
  const Eigen::Vector2d r(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d s(-r.y(), r.x());
  const Eigen::Vector3d a = frame * (eu.dot(r) * r), b = frame * (ev.dot(s) * s);
  return { center - a - b, center + a - b, center + a + b, center - a + b };
}

} // namespace tqm
