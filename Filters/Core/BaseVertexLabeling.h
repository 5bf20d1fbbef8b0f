// BaseVertexLabeling: the vertex splits of the paper's section 4.2, done on the labels.
//
// Stage 1 gives one cell per feature. The base triangulation has one vertex per site and per
// curve-segment endpoint, so every curve cell is split in two: a vertex of the cell goes to the
// endpoint on its side of the curve's midpoint, measured by the arc-length position of the nearest
// curve vertex (nearest along edges inside the cell). Curve segments that share an endpoint share
// its base vertex, so their halves merge into one cell. The interface between a segment's two
// halves crosses the curve at its midpoint, and the dual of the split labelling has the segment as
// the edge between its endpoints.
#ifndef tqm_BaseVertexLabeling_h
#define tqm_BaseVertexLabeling_h

#include "FeatureSet.h"
#include "SurfaceMesh.h"

#include <array>
#include <vector>

namespace tqm
{

struct BaseVertex
{
  int MeshVertex = -1; ///< the surface vertex it sits on
  int Feature = -1;    ///< the site, or the first curve segment ending there
};

struct BaseVertexLabeling
{
  std::vector<BaseVertex> Vertices;
  /// #V: the base vertex whose cell each surface vertex is in.
  std::vector<int> Label;
  /// Per feature: its base vertices ({site, -1} for a site, {first end, last end} for a segment).
  std::vector<std::array<int, 2>> FeatureEnds;
};

/// Splits the cells of a stage-1 labelling into cells of base vertices.
/// @param[in] mesh  the surface
/// @param[in] features  the features the labels refer to
/// @param[in] featureLabel  #V stage-1 labels (feature indices)
/// @param[out] labeling  base vertices and the split labels
void baseVertexLabeling(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const std::vector<int>& featureLabel,
  BaseVertexLabeling& labeling);

} // namespace tqm

#endif
