// NearestRectangle: the rectangle closest to a quad, in the least-squares sense over its four
// corners. Stage 4 pulls every quad toward it: a rectangle has no corner deviation, whatever its
// side ratio, so the pull squares corners without forcing the templates' quads to be squares.
//
// With the corners written as c + A u_i, u_i = (-1,-1), (1,-1), (1,1), (-1,1), the best affine fit
// has c the centroid and A's columns eu = (p1 + p2 - p0 - p3) / 4, ev = (p2 + p3 - p0 - p1) / 4
// (the u_i are orthogonal). The nearest rectangle replaces A by [a r, b n x r] with r a unit
// tangent: maximizing (eu . r)^2 + (ev . (n x r))^2 over r, the top eigenvector of a 2x2 matrix.
#ifndef tqm_NearestRectangle_h
#define tqm_NearestRectangle_h

#include <Eigen/Core>

#include <array>

namespace tqm
{

/// The corners, in the quad's order, of the rectangle nearest to the quad `corners` among those
/// in the plane through their centroid normal to unit `n` and turning the same way around n (a
/// counter-clockwise quad seen from n stays so). A side that the quad reverses (a fold) comes out
/// of zero or negative length rather than flipped: the fit does not undo folds.
std::array<Eigen::Vector3d, 4> nearestRectangle(const std::array<Eigen::Vector3d, 4>& corners,
  const Eigen::Vector3d& n);

} // namespace tqm

#endif
