// MeanValueParametrization: Floater's mean value coordinates map a triangulated disk onto a plane
// domain with its boundary fixed.
//
// Every interior vertex becomes the weighted average of its neighbours, with the weight of edge
// (i, j) equal to (tan(a/2) + tan(b/2)) / |x_i - x_j|, a and b the angles at x_i of the two faces
// on the edge. The weights are positive, so when the boundary goes to a convex polygon and no
// interior edge joins two vertices of one straight side, the map is one-to-one (Floater 2003). The
// weights are not symmetric: one sparse LU solve with two right-hand sides. Where only a one-to-one
// map is needed, not Floater's, the symmetrized weights w_ij + w_ji (positive too, so Tutte's
// theorem still applies) give a positive definite system and a cheaper Cholesky solve.
#ifndef tqm_MeanValueParametrization_h
#define tqm_MeanValueParametrization_h

#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace tqm
{

enum class EdgeWeights
{
  MeanValue,            ///< Floater's mean value weights
  SymmetrizedMeanValue, ///< w_ij + w_ji
};

/// Places the interior vertices of a disk.
/// @param[in] V  #V by 3 positions
/// @param[in] F  faces (indices into V), consistently oriented
/// @param[in] boundary  the vertices whose positions are given
/// @param[in] boundaryUV  #boundary by 2: their positions in the plane
/// @param[out] UV  #V by 2 positions in the plane (the boundary's copied)
/// @param[in] weights  see EdgeWeights
/// @return an error when the system is singular (a vertex not connected to the boundary)
Status meanValueParametrization(const std::vector<Eigen::Vector3d>& V,
  const std::vector<std::array<int, 3>>& F,
  const std::vector<int>& boundary,
  const Eigen::MatrixX2d& boundaryUV,
  Eigen::MatrixX2d& UV,
  EdgeWeights weights = EdgeWeights::MeanValue);

/// A boundary for a disk that is not a polygon: its loop on the unit circle, spaced by arc length,
/// the first vertex at angle 0.
/// @param[in] V  positions
/// @param[in] loop  the boundary loop (indices into V)
/// @return #loop by 2 positions in the plane
Eigen::MatrixX2d circleByArcLength(const std::vector<Eigen::Vector3d>& V,
  const std::vector<int>& loop);

} // namespace tqm

#endif
