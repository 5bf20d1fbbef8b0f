// TemplateQuadMesh: the all-quad mesh of the templates laid on T, placed on the surface.
//
// Every triangle pair of the arrangement gets the regular template and every unpaired triangle the
// singular one (QuadTemplates). Points at a base vertex or at a step along an edge of T are made
// once and shared by the templates on both sides, so the mesh is conforming (no duplicate points,
// no T-junctions); BaseDomain places them on the surface.
#ifndef tqm_TemplateQuadMesh_h
#define tqm_TemplateQuadMesh_h

#include "BaseDomain.h"
#include "QuadTemplates.h"
#include "TemplateArrangement.h"

namespace tqm
{

struct QuadMesh
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 4>> Quads; ///< oriented like the surface
  std::vector<int> QuadTriangle;         ///< per quad: the triangle of T holding its centre
  std::vector<TemplateType> QuadTemplateType;
  std::vector<int> QuadTemplate; ///< per quad: its template (pairs first, then singular triangles)
  std::vector<int> PointCurve;   ///< per point: the curve segment it lies on, or -1
  std::vector<int> PointBaseVertex; ///< per point: the base vertex it is, or -1
};

/// Per point of the quads: 1 on the boundary (an edge that only one quad uses).
std::vector<char> boundaryPoints(const QuadMesh& mesh);
std::vector<char> boundaryPoints(size_t pointCount, const std::vector<std::array<int, 4>>& quads);

/// The extraordinary points: interior ones (see boundaryPoints) with other than four quads.
int extraordinaryPointCount(size_t pointCount, const std::vector<std::array<int, 4>>& quads);

/// Lays the templates with n segments on every edge of T (the paper's uniform resolution) and
/// places their points.
/// @param[in] domain  T and its patches, prepared
/// @param[in] arrangement  the pairing of T's triangles
/// @param[in] n  segments per edge of T (>= 1; even when a triangle is unpaired)
/// @param[out] mesh  the quad mesh
Status buildTemplateQuadMesh(const BaseDomain& domain,
  const TemplateArrangement& arrangement,
  int n,
  QuadMesh& mesh);

/// The same with segments[e] segments on edge e of T: at least 1, equal on opposite sides of
/// every pair's quad, a common multiple of those two on its diagonal, and fitting every unpaired
/// triangle (singularTemplateFits); fails naming the pair or triangle otherwise.
Status buildTemplateQuadMesh(const BaseDomain& domain,
  const TemplateArrangement& arrangement,
  const std::vector<int>& segments,
  QuadMesh& mesh);

} // namespace tqm

#endif
