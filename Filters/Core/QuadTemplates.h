// QuadTemplates: the quad patterns laid on the triangles of T (paper section 5.1), given how many
// segments (quad edges) every edge of T gets; the paper gives all of them the same number n.
//
//  - Regular: two triangles (a, b, c) and (b, a, d) paired across their edge (a, b) form the quad
//    (a, d, b, c), covered by an n1 x n2 grid: n1 segments on its opposite sides (a, d) and (c, b),
//    n2 on (a, c) and (d, b). Its edges follow the four outer edges of T, and (a, b) is a
//    diagonal of the grid.
//  - Singular: one triangle (a, b, c) with s_ab, s_bc, s_ca segments on its sides, split into three
//    grids at a centre point (a valence-3 vertex) and a point on each side: at a,
//    u x v with u = (s_ab + s_bc - s_ca) / 2 along (a, b) and v = (s_bc + s_ca - s_ab) / 2 along
//    (a, c), and so on around. So the three counts must have an even sum and each be less than the
//    other two together; with n everywhere, three n/2 x n/2 grids at the midpoints.
// Every template vertex says where it lies on T: at a base vertex, at step k of an edge's segments,
// or inside a triangle (barycentric coordinates), so templates on both sides of an edge share
// their edge vertices exactly. New patterns are new functions returning a QuadTemplate.
#ifndef tqm_QuadTemplates_h
#define tqm_QuadTemplates_h

#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace tqm
{

enum class TemplateType
{
  Regular = 0,
  Singular = 1,
};

/// The number of segments of the edge of T joining base vertices a and b.
using EdgeSegments = std::function<int(int a, int b)>;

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
  int Step = 0;                      ///< BaseEdge: k of the edge's segments, counted from Edge[0]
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

/// The quad (a, d, b, c) of triangles first = (a, b, c) and second = (b, a, d), which share the
/// edge (a, b): its diagonal.
std::array<int, 4> pairQuad(const std::vector<std::array<int, 3>>& triangles,
  int first,
  int second);

/// The regular template on triangles `first` and `second` of T, which share an edge.
/// @param[in] triangles  T's triangles
/// @param[in] first, second  the pair
/// @param[in] segments  per edge of T, >= 1: equal on opposite sides of the pair's quad, and on the
///   shared edge (the grid's diagonal) a common multiple of the two
QuadTemplate regularTemplate(const std::vector<std::array<int, 3>>& triangles,
  int first,
  int second,
  const EdgeSegments& segments);

/// The resolution giving a quad mesh with about half the surface's vertices (mean edge about 1.5
/// times the surface's): a template pair of resolution n holds about n^2 points, so n is
/// sqrt(#V / #triangles of T), rounded to an even number (singular templates need one), at least 2.
int automaticTemplateResolution(int surfaceVertexCount, int baseTriangleCount);

/// The resolution stage 3 lays its templates at when stage 4 splits every quad into split x split
/// (coarse to fine) to reach `resolution`: resolution / split; fails unless split divides it.
Status coarseTemplateResolution(int resolution, int split, int& coarse);

/// The coarse-to-fine split for a requested one: itself when above 0, none (1) with adaptive
/// resolution; 0 (automatic) splits large resolutions (finely sampled surfaces), where the
/// smoothing's sweeps converge slowly and the split mesh starts near its rest (see
/// QuadMeshRefinement.h): 4 from a resolution of 32, 2 from 24, none below, the coarse resolution
/// even (singular templates need it). Where the resolution is not such a multiple, the next split
/// that fits is taken, or, if `adjustable` (an automatic resolution, about right only), the
/// resolution moves by 2 to the nearest that fits (up first), but not from below 24.
/// @param[in,out] resolution  quad edges per edge of T
/// @return the split
int coarseToFineSplit(int requested, bool adaptive, bool adjustable, int& resolution);

/// Whether a triangle with these side segments can hold the singular template: an even sum, and
/// each side shorter than the other two together.
bool singularTemplateFits(int sab, int sbc, int sca);

/// Fails, naming the first unpaired triangle (partner -1), where `resolution` segments on every
/// edge cannot hold its singular template (an odd resolution).
Status checkUniformResolution(const std::vector<int>& partner, int resolution);

/// The singular template on triangle t of T; its sides' segments must fit (singularTemplateFits).
QuadTemplate singularTemplate(const std::vector<std::array<int, 3>>& triangles,
  int t,
  const EdgeSegments& segments);

} // namespace tqm

#endif
