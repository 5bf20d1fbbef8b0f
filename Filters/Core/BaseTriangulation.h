// BaseTriangulation: the coarse triangulation T whose vertices are the sites and curve endpoints,
// read off a labelling of the surface by base vertex (BaseVertexLabeling) as its dual.
//
// The labelling partitions the surface exactly once every face is split into the pieces around its
// corners (through its edge midpoints and, on a face with three labels, its centroid), each piece
// going to its corner's cell. A cell is then a surface with boundary homotopic to the subcomplex of
// its vertices; two cells meet along arcs through edge midpoints; three meet only at the centroids
// of the faces whose corners carry three labels. So T has one triangle per such face, oriented like
// it, and no junction of four or more cells can occur. PatchLayout cuts the surface along this
// partition (and may then flip edges of T, which is from then on not quite the dual).
//
// extractBaseTriangulation() also checks that T is what the later stages need, and otherwise says
// why, naming the cells (base vertices) concerned, so that sites can be inserted there:
//  - every cell is a disk and two cells meet along at most one interface (the closed-ball
//    property);
//  - every edge of T has two triangles, in opposite directions, or one when it is a boundary
//    segment;
//  - the triangles around every vertex form one fan; V - E + F equals the surface's Euler
//    characteristic;
//  - every curve segment is an edge of T between its two endpoints, and no two segments are the
//    same edge.
#ifndef tqm_BaseTriangulation_h
#define tqm_BaseTriangulation_h

#include "BaseVertexLabeling.h"
#include "DecompositionTopology.h"

#include <string>

namespace tqm
{

struct BaseTriangulation
{
  std::vector<BaseVertex> Vertices;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::array<int, 2>> Edges; ///< smaller base vertex first, in increasing order
  /// Per edge: the curve segment (feature index) it reproduces, or -1.
  std::vector<int> EdgeFeature;
  /// Per edge: 1 when it is a boundary segment (one triangle).
  std::vector<char> EdgeOnBoundary;
  /// Per triangle: the surface face whose three corners carry its three base vertices as labels;
  /// -1 for a triangle an edge flip made (WideCornerFlips).
  std::vector<int> TriangleFace;

  int eulerCharacteristic() const
  {
    return static_cast<int>(this->Vertices.size()) - static_cast<int>(this->Edges.size()) +
      static_cast<int>(this->Triangles.size());
  }
  /// The edge joining base vertices a and b, or -1.
  int findEdge(int a, int b) const;
};

struct BaseTriangulationProblem
{
  std::vector<int> Cells; ///< base vertices whose cells are concerned
  std::vector<int> Faces; ///< surface faces concerned (a junction), may be empty
  std::string Description;
  /// A problem of the cells themselves (not a disk, meeting twice, a bad junction), rather than one
  /// that follows from those (an edge or a fan of T).
  bool Root = false;
};

/// Reads T off a base-vertex labelling and checks it.
/// @param[in] mesh  the surface
/// @param[in] features  the features
/// @param[in] labeling  the split labelling (baseVertexLabeling)
/// @param[out] T  the base triangulation, meaningful only when no problem is found
/// @param[out] problems  why T is not valid; empty when it is
void extractBaseTriangulation(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const BaseVertexLabeling& labeling,
  BaseTriangulation& T,
  std::vector<BaseTriangulationProblem>& problems);

} // namespace tqm

#endif
