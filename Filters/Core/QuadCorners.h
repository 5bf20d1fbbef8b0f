// QuadCorners: the scaled Jacobians of a quad's corners, as vtkMeshQuality measures them (the sine
// of each corner angle, signed by a normal), for stage 3's doublet repair and stage 4's fold
// checks. A corner with a side of no length scores 0; a quad is inverted when its worst corner
// against its own normal is not positive.
#ifndef tqm_QuadCorners_h
#define tqm_QuadCorners_h

#include <Eigen/Core>

#include <array>
#include <vector>

namespace tqm
{

/// Twice a quad's vector area: the cross product of its diagonals, along its own normal.
Eigen::Vector3d quadVectorArea(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad);

/// Scaled Jacobian of corner c of a quad against the unit normal n: sin of the corner angle,
/// signed.
double cornerScaledJacobian(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad,
  int c,
  const Eigen::Vector3d& n);

/// The quad's worst corner against the unit normal n.
double worstCornerAgainst(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad,
  const Eigen::Vector3d& n);

/// The quad's worst corner against its own normal (along `own`, its vector area; 0 when the quad
/// has no area).
double ownWorstCorner(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad,
  const Eigen::Vector3d& own);
double ownWorstCorner(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& quad);

/// The quad's shortest side over its longest, in [0, 1] (0 when every side has no length): how
/// far it is from collapsing into a strip, which no corner measure sees (a thin rectangle has
/// square corners).
double edgeRatio(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& quad);

/// The mean length of the quads' sides (a side shared by two quads counted twice); 1 with no quads.
double meanEdgeLength(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads);

/// How far the quad is bent, in degrees: the angle between the normals of the two triangles a
/// diagonal splits it into, for the diagonal where that is smaller (four points in space admit
/// either triangulation; a split with a triangle of no area is skipped). 0 for a planar convex
/// quad, 180 for a bow tie; one triangle turned about a diagonal by t gives at most t (below 90
/// for a square, more for a long kite). Over 90 the quad is folded onto itself whichever way it is
/// split, as a quad wrapped over a thin ridge is, which the corners' scaled Jacobians, measured
/// against the quad's own mean normal, need not see. 0 when neither split has two triangles with
/// area.
double quadBend(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& quad);

/// A quad bent more than this many degrees (quadBend) is folded over a ridge: the statistics count
/// it (FoldedOverQuads) and stage 4's unfolding sweeps open it.
constexpr double FoldedOverBend = 90.0;

} // namespace tqm

#endif
