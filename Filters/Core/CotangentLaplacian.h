// CotangentLaplacian: the discrete Laplace operator of a triangle mesh with cotangent weights.
//
// L is the symmetric positive semidefinite "stiffness" matrix: L(i,j) = -w_ij for every edge ij and
// L(i,i) = sum_j w_ij, with w_ij = (cot a_ij + cot b_ij) / 2, a_ij and b_ij the angles opposite
// edge ij (one of them on a boundary edge). So L has zero row sums, L * u = 0 for constant u, and,
// on a planar mesh, for every linear u at the interior vertices.
//
// Sign convention: libigl's cotmatrix is -L.
#ifndef tqm_CotangentLaplacian_h
#define tqm_CotangentLaplacian_h

#include "SurfaceMesh.h"

#include <Eigen/SparseCore>

#include <vector>

namespace tqm
{

struct CotangentLaplacianOptions
{
  /// Replace negative edge weights (edges opposite obtuse angles on non-Delaunay meshes) by zero.
  /// Keeps L an M-matrix, so harmonic functions obey the discrete maximum principle, at the cost of
  /// exact linear precision on non-Delaunay meshes. Default: true.
  bool ClampNegativeWeights = true;

  /// A face whose area is below this fraction of its longest edge squared contributes nothing (its
  /// cotangents are not meaningful). Default: 1e-10.
  double DegenerateFaceTolerance = 1e-10;
};

struct CotangentLaplacianReport
{
  /// Faces that were skipped as geometrically degenerate (zero area), in increasing order.
  std::vector<int> DegenerateFaces;
};

/// Assembles the cotangent Laplacian of a mesh.
/// @param[in] mesh  the triangle mesh
/// @param[in] options  weight options
/// @param[out] L  #V by #V symmetric positive semidefinite matrix (see the sign convention above)
/// @param[out] report  the faces skipped as degenerate
///
/// An edge whose faces are all degenerate gets a tiny positive weight (1e-8 of the mean weight) so
/// that the mesh stays connected for the solver.
void cotangentLaplacian(const SurfaceMesh& mesh,
  const CotangentLaplacianOptions& options,
  Eigen::SparseMatrix<double>& L,
  CotangentLaplacianReport& report);

} // namespace tqm

#endif
