// QuadMeshRefinement: every quad of a quad mesh split into k x k quads, for stage 4's
// coarse-to-fine smoothing.
//
// Templates nest: the regular template with k n segments per edge of T is the one with n segments,
// every quad split into k x k, and so is the singular one. So the template mesh at a fine
// resolution can be had by smoothing the mesh at a k times coarser one and splitting its quads:
// the smoothing's rectangle fits converge slowly (like as-rigid-as-possible's local and global
// steps, over many sweeps on large meshes), and on the coarse mesh a sweep costs k^2 times less
// and the fits settle in fewer sweeps; the fine mesh then starts near its own rest. (Where stage 3
// merged or rotated a doublet, the split mesh differs from the fine templates there: its quads
// are those of the coarse mesh's fix, split.)
//
// New points are placed where the bilinear map of their quad puts them, then onto the surface, or,
// on an edge along a curve (both ends on it: points that slide on it, or one such and one of the
// curve's ends), onto the curve, where they slide in turn: at its closest points to the edge's
// chord, or, where those pile up (the curve bends away from the chord at an end), evenly by arc
// length between the edge's ends.
#ifndef tqm_QuadMeshRefinement_h
#define tqm_QuadMeshRefinement_h

#include "QuadMeshSmoothing.h"

namespace tqm
{

struct RefinedQuadMesh
{
  /// The coarse mesh's points first (their indices stay), then every edge's new points, then
  /// every quad's inner ones.
  std::vector<Eigen::Vector3d> Points;
  /// Coarse quad q becomes quads k^2 q to k^2 (q + 1) - 1, oriented as it was.
  std::vector<std::array<int, 4>> Quads;
  std::vector<PointConstraint> Constraints; ///< per point: the coarse ones', and the new ones'
  /// Per point: the coarse quad and its bilinear coordinates there (u along corner 0 to 1, v along
  /// 0 to 3) a new point was placed by; the coarse points have -1 and (0, 0).
  std::vector<int> ParentQuad;
  std::vector<Eigen::Vector2d> ParentCoordinates;
};

/// Splits every quad into k x k.
/// @param[in] points  the quad mesh's points
/// @param[in] quads  its quads
/// @param[in] constraints  per point (as smoothQuadMesh takes them)
/// @param[in] polylines  the curves constrained points lie on
/// @param[in] project  onto the surface (for the new free points)
/// @param[in] k  the split, >= 1
/// @param[out] refined  the finer mesh
Status refineQuadMesh(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<PointConstraint>& constraints,
  const std::vector<std::vector<Eigen::Vector3d>>& polylines,
  const SurfaceProjection& project,
  int k,
  RefinedQuadMesh& refined);

} // namespace tqm

#endif
