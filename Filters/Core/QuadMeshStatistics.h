// QuadMeshStatistics: how good a quad mesh is, in the measures the project reports (the scaled
// Jacobian and corner angles come from vtkMeshQuality in the VTK layer).
//
//  - corner deviation: |90 degrees - corner angle| over all corners (mean, 95th percentile, max);
//  - bend: per quad the angle between the normals of its two triangles (QuadCorners' quadBend); a
//    quad bent more than 90 degrees is folded over a ridge, which no corner measure sees;
//  - valences (edges at a point): interior points of valence other than 4 are extraordinary;
//    boundary points (on an edge used once) of valence other than 3 are counted apart; the
//    histogram of all valences;
//  - two-sided Hausdorff distance between the quad mesh (its quads split into triangles) and the
//    surface, measured from the points of each to the other (vertex-sampled);
//  - feature alignment: the largest distance from a quad point marked on a curve to that curve's
//    path on the surface.
#ifndef tqm_QuadMeshStatistics_h
#define tqm_QuadMeshStatistics_h

#include "ParallelFor.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <map>
#include <vector>

namespace tqm
{

struct QuadMeshStatistics
{
  double MeanCornerDeviation = 0.0; ///< degrees
  double P95CornerDeviation = 0.0;
  double MaxCornerDeviation = 0.0;
  std::vector<double> Bend; ///< per quad, degrees (see quadBend)
  double MaxBend = 0.0;
  int FoldedOverQuads = 0;             ///< bent more than 90 degrees
  int ExtraordinaryVertices = 0;       ///< interior, valence != 4
  int IrregularBoundaryVertices = 0;   ///< on the boundary, valence != 3
  std::map<int, int> ValenceHistogram; ///< valence -> points
  std::vector<int> Valence;            ///< per point: its edges
  double HausdorffDistance = 0.0;      ///< absolute
  double FeatureAlignmentError = 0.0;  ///< absolute; 0 without curves
};

/// Measures a quad mesh against its surface.
/// @param[in] points, quads  the quad mesh
/// @param[in] surface  the input surface
/// @param[in] pointCurve  per point: the index into curves of the curve it lies on, or -1
/// @param[in] curves  polylines of the curves' paths
/// @param[out] statistics  the measures
/// @param[in] parallel  runs the distance queries (the result does not depend on it)
void quadMeshStatistics(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const SurfaceMesh& surface,
  const std::vector<int>& pointCurve,
  const std::vector<std::vector<Eigen::Vector3d>>& curves,
  QuadMeshStatistics& statistics,
  const ParallelExecutor& parallel = {});

} // namespace tqm

#endif
