// QuadTemplates: the quad patterns laid on the triangles of T (paper section 5.1), at a resolution
// of n segments per edge of T.
//
//  - Regular: two triangles (a, b, c) and (b, a, d) paired across their edge (a, b) form the quad
//    (a, d, b, c), covered by an n x n grid; its edges follow the four outer edges of T, and (a, b)
//    is a diagonal of the grid.
//  - Singular: one triangle (a, b, c) split into three quads at its centre and edge midpoints, each
//    an n/2 x n/2 grid (so n must be even); the centre is a valence-3 vertex.
// Every template vertex says where it lies on T: at a base vertex, at step k of n along an edge of
// T, or inside a triangle (barycentric coordinates), so templates on both sides of an edge share
// their edge vertices exactly. New patterns are new functions returning a QuadTemplate.
#ifndef tqm_QuadTemplates_h
#define tqm_QuadTemplates_h

#include <Eigen/Core>

#include <array>
#include <vector>

namespace tqm
{

enum class TemplateType
{
  Regular = 0,
  Singular = 1,
};

struct TemplatePoint
{
  enum class Where
  {
    BaseVertex,
    BaseEdge,
    Inside,
  };
  Where Kind = Where::Inside;
  int Vertex = -1;                   ///< BaseVertex: the base vertex
  std::array<int, 2> Edge{ -1, -1 }; ///< BaseEdge: its ends, smaller first
  int Step = 0;                      ///< BaseEdge: k of n, counted from Edge[0]
  int Triangle = -1;                 ///< the triangle of T the point is given in
  Eigen::Vector3d Barycentric = Eigen::Vector3d::Zero(); ///< in Triangle's corner order
};

struct QuadTemplate
{
  TemplateType Type = TemplateType::Regular;
  std::vector<int> Triangles; ///< the triangles of T it covers
  std::vector<TemplatePoint> Points;
  std::vector<std::array<int, 4>> Quads; ///< into Points, oriented like T
  std::vector<int> QuadTriangle;         ///< per quad: the triangle of T holding its centre
};

/// The regular template on triangles `first` and `second` of T, which share an edge.
/// @param[in] triangles  T's triangles
/// @param[in] first, second  the pair
/// @param[in] n  segments per edge of T, >= 1
QuadTemplate regularTemplate(const std::vector<std::array<int, 3>>& triangles,
  int first,
  int second,
  int n);

/// The resolution giving a quad mesh with about half the surface's vertices (mean edge about 1.5
/// times the surface's): a template pair of resolution n holds about n^2 points, so n is
/// sqrt(#V / #triangles of T), rounded to an even number (singular templates need one), at least 2.
int automaticTemplateResolution(int surfaceVertexCount, int baseTriangleCount);

/// The singular template on triangle t of T; n must be even.
QuadTemplate singularTemplate(const std::vector<std::array<int, 3>>& triangles, int t, int n);

} // namespace tqm

#endif
