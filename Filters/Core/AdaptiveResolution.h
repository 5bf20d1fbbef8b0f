// AdaptiveResolution: how many segments (quad edges) every edge of T gets, following the edges'
// lengths on the surface, where the paper gives every edge the same number. With one number a
// short edge's quads are as many as a long one's: thin quads wherever T's triangles are uneven.
//
// The templates constrain the counts (QuadTemplates): the opposite sides of a pair's quad have one
// count, so the edges fall into classes (chains of quads), each with one count; an unpaired
// triangle needs an even sum of its three and each less than the other two together. A class's
// count is meanSegments times the square root of its mean length over the mean length of T's
// edges (pairs' diagonals left out): halfway, geometrically, between the paper's one count and
// counts in proportion to length (a class mixes long and short edges, and proportional counts
// distorted those more on the shared cases). Classes at an unpaired triangle are rounded to even
// counts (so every sum is even), the others to any count, at least 1. An unpaired triangle that
// does not fit then gets its shortest side's class raised, 2 at a time, until it does (counts only
// grow and never beyond the triangle's longest side, so this ends). A pair's diagonal gets the
// least common multiple of its quad's two counts, so the grid's points on it are steps of the
// edge. shortEdgeResolution() keeps the paper's one count on every class but the short ones (the
// default of stage 3); adaptiveResolution() follows every class's length.
#ifndef tqm_AdaptiveResolution_h
#define tqm_AdaptiveResolution_h

#include "Status.h"

#include <array>
#include <vector>

namespace tqm
{

/// Per edge of T, its segments, as buildTemplateQuadMesh takes them.
/// @param[in] triangles  T's triangles
/// @param[in] edges  T's edges (every side of a triangle is one)
/// @param[in] edgeLength  per edge, its length on the surface
/// @param[in] partner  per triangle, the one it is paired with, or -1 (TemplateArrangement)
/// @param[in] meanSegments  the count of an edge of mean length, >= 1 (odd is fine)
/// @param[out] segments  per edge; empty when the input is inconsistent (the error says where)
Status adaptiveResolution(const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::array<int, 2>>& edges,
  const std::vector<double>& edgeLength,
  const std::vector<int>& partner,
  int meanSegments,
  std::vector<int>& segments);

/// Per edge of T, `resolution` segments but on the classes of short edges: a class whose mean
/// length is below `shortRatio` times the mean edge length gets resolution times the square root of
/// its length over that, rounded as above (at least 1, or 2 at an unpaired triangle; raised where
/// an unpaired triangle does not fit). A uniform count gives a sliver of T, between base vertices
/// close together, as many quads as a large triangle: all of them degenerate (mech-holes-shark
/// with 0.15: eight such triangles of T, 8 % of the quads, held 28 % of the corner deviation).
/// With no class that short, every edge gets `resolution`, as buildTemplateQuadMesh's uniform
/// count gives it; like that count, an odd resolution fails where a triangle is unpaired.
/// @param[in] shortRatio  in [0, 1]; 0: every edge gets `resolution`
Status shortEdgeResolution(const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::array<int, 2>>& edges,
  const std::vector<double>& edgeLength,
  const std::vector<int>& partner,
  int resolution,
  double shortRatio,
  std::vector<int>& segments);

} // namespace tqm

#endif
