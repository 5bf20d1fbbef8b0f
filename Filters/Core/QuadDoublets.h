// QuadDoublets: removing the doublets of a quad mesh.
//
// A doublet is an interior point with two quads, (v, a, b, c) and (v, c, d, a): they share both
// of v's edges, so each has a corner of about 180 degrees at v, two nearly degenerate quads. The
// templates make one wherever an inner base vertex of T has four triangles, paired so that both
// pairs' diagonals end at it. Where v may go, the two quads are merged into (a, b, c, d) and v
// dropped: a conforming all-quad mesh of the same Euler characteristic (one point, two edges and
// one quad fewer); a and c each lose an edge, and should that make one of them a doublet, it goes
// too. Where v must stay (a user's site, a curve point), an edge of its two quads away from it is
// rotated instead: with the quad across, the quad it belongs to makes a hexagon, split again by
// the diagonal from v, so v gets a third edge (and the three other points touched change
// valence). Boundary points are left alone.
#ifndef tqm_QuadDoublets_h
#define tqm_QuadDoublets_h

#include "TemplateQuadMesh.h"

#include <vector>

namespace tqm
{

struct DoubletReport
{
  int Merged = 0;  ///< points dropped, their two quads merged
  int Rotated = 0; ///< held points given a third edge
};

/// Removes every interior doublet: merged where its point is not held (in order of the points'
/// indices, so the result depends on nothing else), else by an edge rotation where one betters
/// the worst corner of the quads there and turns no curve's edge. The points and quads that
/// remain keep their order and data; a merged quad keeps the first quad's (triangle of T,
/// template).
/// @param[in,out] mesh  an oriented, manifold quad mesh
/// @param[in] held  per point: 1 where it must stay
DoubletReport removeDoublets(QuadMesh& mesh, const std::vector<char>& held);

} // namespace tqm

#endif
