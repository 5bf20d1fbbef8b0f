// WideCornerFlips: edge flips of the base triangulation T that take wide corners out of its
// patches.
//
// T is the dual of the cells, and the dual knows nothing of angles. Where three base vertices lie
// along one straight crease (a feature curve whose segments meet at about 180 degrees), the
// triangle on them is a sliver: its patch has a corner of nearly a straight angle at the middle
// vertex, or wider where it wraps round it, and its templates put flat quad corners there that
// smoothing cannot mend. Flipping the sliver's third edge (a free edge, not a curve or boundary
// segment) joins the wide corner to the vertex across that edge and splits the wide angle in two.
//
// A flip works on the surface already cut into patches: the two patches on the edge form a disk
// bounded by four paths; it is mapped onto the unit circle by mean value coordinates and the new
// path is the straight chord there from the wide corner to the opposite corner (as the paths of
// PatchLayout are), so it stays inside the disk and meets no other path.
//
// A flip is made only next to curves or the boundary (one of the four base vertices of its two
// triangles ends a curve or boundary segment: on smooth surfaces, site insertion splits wide
// patches better), only where it clearly lowers the widest corner of its two patches (the corners
// it merges, at the ends of the old edge, stay 30 degrees narrower than the one it splits and below
// 130 degrees), where it leaves every base vertex at least three edges (two on a boundary) and
// makes no second edge between two base vertices. The widest corner goes first; an edge made by a
// flip is not flipped again, so there are at most as many flips as edges.
#ifndef tqm_WideCornerFlips_h
#define tqm_WideCornerFlips_h

#include "BaseTriangulation.h"
#include "EditableTriangleMesh.h"
#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace tqm
{

/// Per triangle of T, the surface angle of its patch at each of its corners (radians, in the
/// order of T.Triangles), summed over the patch's faces at the corner's mesh vertex.
/// @param[in] positions  the surface's vertices
/// @param[in] faces  its faces
/// @param[in] facePatch  per face: the triangle of T whose patch it is in
/// @param[in] T  the base triangulation
std::vector<std::array<double, 3>> patchCornerAngles(const std::vector<Eigen::Vector3d>& positions,
  const std::vector<std::array<int, 3>>& faces,
  const std::vector<int>& facePatch,
  const BaseTriangulation& T);

/// Whether flipWideCorners() would flip an edge of T whose patches have these corner angles
/// (patchCornerAngles).
bool hasWideCornerFlip(const BaseTriangulation& T,
  const std::vector<std::array<double, 3>>& angles,
  double wideAngle);

/// Flips the free edges of T opposite patch corners wider than `wideAngle`, where that helps.
/// @param[in,out] surface  the surface cut into patches (Region: the triangle of T per face);
///   the new paths split its edges, and the flipped patches' faces get a new Sector and UV (their
///   disk's map onto the circle)
/// @param[in,out] T  the base triangulation; a flipped triangle's TriangleFace becomes -1
/// @param[in,out] edgePaths  per edge of T, its path of surface vertices from T.Edges[e][0] to
///   T.Edges[e][1]
/// @param[in] wideAngle  radians; corners wider than this are split where a flip can
/// @param[out] flips  how many edges were flipped
Status flipWideCorners(EditableTriangleMesh& surface,
  BaseTriangulation& T,
  std::vector<std::vector<int>>& edgePaths,
  double wideAngle,
  int& flips);

} // namespace tqm

#endif
