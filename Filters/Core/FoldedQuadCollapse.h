// FoldedQuadCollapse: stage 4's last resort against a fold its moves cannot open.
//
// A quad can stay inverted when every move of its points that would open it folds another quad
// around them, and those quads' points are held by theirs in turn (a dart of free points pinned
// in a crumpled template). Moving points cannot help there; changing the mesh can: the inverted
// quad (a, b, c, d) is collapsed along a diagonal, a and c merged into one point, so the quad
// goes, and its sides b-a and b-c become one edge, as do d-a and d-c. The result is a conforming
// all-quad mesh of the same Euler characteristic (one point, two edges and one quad fewer),
// oriented as before; b and d each lose an edge, the merged point has the edges of both.
//
// A diagonal is collapsed only where that keeps the mesh manifold and every feature: at most one
// end held (a site, a curve or a boundary point), the free one interior, no quad but this one and
// no edge joining them, b and d their only common neighbours, and b and d keeping three edges or
// more inside (else they would be doublets), two on the boundary. A held end stays where it is,
// with its constraint, and the free end merges into it (a fold beside a crease: rocker-arm-sharp40
// at resolution 32; at the boundary: camelhead Loop-subdivided twice at resolution 32, split by
// 4); between two free ends, of the diagonals and the merged point's places (either
// end, or their midpoint on the surface), the one whose quads' worst corner is best is taken.
// Quads are collapsed in order of their indices, and none touching the quads around an earlier
// collapse of the same call, so the result depends on nothing else.
//
// Beside a curve a collapse leaves a flat quad: in the row of quads along the curve, (a, b, e, d)
// with d-e on the curve, either diagonal takes a quad from d or e on that side, and a curve point
// that had two there keeps one, whose corner at it lies between two sides on the curve (straight;
// collapsing that quad in turn only moves the flaw to the next one along the row: rocker-arm
// Loop-subdivided twice, rocker-arm-sharp40 at resolution 32). So after the collapses such a flat
// quad (m, n, f, p), straight at m, n and p on m's curve (or its ends), f free, and the quad across
// its side n-f or f-p have that edge turned: of the hexagon the two quads make, the diagonal from
// m instead, so that m has two quads on that side, taken from the neighbour along the curve (n or
// p) whose fan there goes on past the second quad; f gives up an edge (it must keep three inside,
// two on the boundary); of the two sides, the one whose new quads' worst corner is best. No point
// moves; the smoothing after the collapse opens the new quads. Only after a collapse: a flat quad
// that none made is left as it is.
#ifndef tqm_FoldedQuadCollapse_h
#define tqm_FoldedQuadCollapse_h

#include "QuadMeshSmoothing.h"

#include <functional>

namespace tqm
{

struct CollapsedQuadMesh
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 4>> Quads; ///< oriented as the input's
  std::vector<PointConstraint> Constraints;
  /// Per point: the input point it is (a merged point: the end kept, the held one, else the
  /// diagonal's first, a); per quad: the input quad it is (a quad of a turned edge: the one whose
  /// place it takes, which shared its curve side or its other points).
  std::vector<int> PointOrigin, QuadOrigin;
  int Collapsed = 0; ///< quads collapsed
  int Turned = 0;    ///< edges turned beside curves after them (see collapseInvertedQuads)
};

/// The number of inverted quads, or flat ones (worst corner against their own normal 1e-6 or less:
/// four points in a line count as not inverted by the scaled Jacobian's sign, and are no better).
int invertedQuadCount(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads);

/// Collapses the inverted (or flat, as invertedQuadCount counts them) quads that allow it, and
/// turns the edges beside the flat quads this leaves at curves (see above).
/// @param[in] points  the quad mesh's points
/// @param[in] quads  its quads, consistently oriented, manifold
/// @param[in] constraints  per point (as smoothQuadMesh takes them)
/// @param[in] project  onto the surface, for a merged point between the diagonal's ends
/// @param[out] result  the mesh with those quads collapsed (a copy of the input if none)
void collapseInvertedQuads(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<PointConstraint>& constraints,
  const SurfaceProjection& project,
  CollapsedQuadMesh& result);

/// Stage 4's last step: collapses the inverted quads that allow it and smooths the result again
/// (`smooth`, in place), up to `passes` times, while quads are inverted and some collapse, keeping
/// a pass only when it leaves fewer inverted quads than before it (else stopping): a collapse's
/// smoothing may open or close other folds. When no pass was kept, `result` is left with
/// Collapsed 0 and no mesh; else it holds the last mesh kept, its origins relative to the input,
/// and Collapsed counts the quads collapsed in the passes kept. Fails only when `smooth` does.
Status collapseFoldsAndSmooth(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<PointConstraint>& constraints,
  const SurfaceProjection& project,
  const std::function<Status(CollapsedQuadMesh&)>& smooth,
  int passes,
  CollapsedQuadMesh& result);

} // namespace tqm

#endif
