// TangentFrame: coordinates for the plane normal to a direction, which stage 4's computations in
// a point's tangent plane (and in a quad's plane) work in.
#ifndef tqm_TangentFrame_h
#define tqm_TangentFrame_h

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tqm
{

/// Unit tangents t1, t2 = n x t1 of the plane normal to unit n, as columns.
inline Eigen::Matrix<double, 3, 2> tangentFrame(const Eigen::Vector3d& n)
{
  Eigen::Matrix<double, 3, 2> frame;
  frame.col(0) = n.unitOrthogonal();
  frame.col(1) = n.cross(frame.col(0));
  return frame;
}

} // namespace tqm

#endif
