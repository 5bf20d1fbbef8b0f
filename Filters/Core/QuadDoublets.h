// QuadDoublets: removing the doublets of a quad mesh.
//
// A doublet is an interior point with two quads, (v, a, b, c) and (v, c, d, a): they share both
// of v's edges, so each has a corner of about 180 degrees at v, two nearly degenerate quads. The
// templates make one wherever an inner base vertex of T has four triangles, paired so that both
// pairs' diagonals end at it. Merging the two into (a, b, c, d) and dropping v leaves a conforming
// all-quad mesh of the same Euler characteristic (one point, two edges and one quad fewer); a and
// c each lose an edge, and should that make one of them a doublet, it goes too. Points the caller
// holds (a user's site, a point on a curve) are never dropped, nor are boundary points.
#ifndef tqm_QuadDoublets_h
#define tqm_QuadDoublets_h

#include "TemplateQuadMesh.h"

#include <vector>

namespace tqm
{

/// Merges the two quads of every interior doublet whose point is not held, in order of the
/// points' indices (so the result does not depend on anything else), and renumbers the points and
/// quads that remain, keeping their order. A merged quad keeps the first quad's data (triangle of
/// T, template).
/// @param[in,out] mesh  an oriented, manifold quad mesh
/// @param[in] held  per point: 1 where it must stay
/// @return how many points were dropped
int removeDoublets(QuadMesh& mesh, const std::vector<char>& held);

} // namespace tqm

#endif
