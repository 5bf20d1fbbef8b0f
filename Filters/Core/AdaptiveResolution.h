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
// edge.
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

} // namespace tqm

#endif
