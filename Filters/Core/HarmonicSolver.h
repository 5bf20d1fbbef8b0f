// HarmonicSolver: one Laplace problem per feature, all sharing one factorization.
//
// Feature i's harmonic function h_i is 1 on the vertices of feature i, 0 on the vertices of every
// other feature, and harmonic (L h_i = 0) at every other vertex (paper Eq. 2). All problems share
// the same set of constrained vertices, so the Laplacian restricted to the free vertices, L_FF, is
// factored once and every problem is a solve L_FF h_F = -L_FC g_C. A vertex shared by k curve
// segments (a common endpoint) has the value 1/k in each of their problems, so that the functions
// sum to one everywhere.
//
// precompute() factors; solve() returns the functions of a block of features, so that memory stays
// O(#V * block) however many features there are.
#ifndef tqm_HarmonicSolver_h
#define tqm_HarmonicSolver_h

#include "FeatureSet.h"
#include "PositiveDefiniteSolver.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace tqm
{

class HarmonicSolver
{
public:
  explicit HarmonicSolver(
    PositiveDefiniteSolver::Backend backend = PositiveDefiniteSolver::Backend::Automatic);

  /// Factors the Laplacian restricted to the vertices that belong to no feature.
  /// @param[in] L  #V by #V symmetric positive semidefinite Laplacian (see CotangentLaplacian.h)
  /// @param[in] features  the features; every connected component must contain one
  Status precompute(const Eigen::SparseMatrix<double>& L, const FeatureSet& features);

  /// The harmonic functions of features [first, first + count). Not for concurrent calls (it reuses
  /// workspace).
  /// @param[out] H  #V by count; column k is h_{first+k}
  Status solve(int first, int count, Eigen::MatrixXd& H) const;

  /// Frees what solve() keeps for its next call (#V by the block's width, several times over).
  void releaseWorkspace() const;

  /// Solves L_FF X = E, E the unit columns of the given free vertices: how the free values respond
  /// to a unit source at each of them.
  /// @param[out] X  #free by #vertices
  Status solveUnitSources(const std::vector<int>& vertices, Eigen::MatrixXd& X) const;

  int featureCount() const { return static_cast<int>(this->Rhs.cols()); }
  /// The free vertices (in no feature), increasing; freeIndex(v) is v's position, or -1.
  const std::vector<int>& freeVertices() const { return this->FreeVertices; }
  int freeIndex(int v) const { return this->FreeIndex[v]; }
  int freeVertexCount() const { return static_cast<int>(this->FreeVertices.size()); }
  PositiveDefiniteSolver::Backend backend() const { return this->Solver.backend(); }
  /// See PositiveDefiniteSolver::preferredBlockSize.
  int preferredBlockSize() const { return this->Solver.preferredBlockSize(); }
  /// Wall-clock seconds spent by precompute() in the factorization (analysis included).
  double factorSeconds() const { return this->FactorTime; }

private:
  PositiveDefiniteSolver Solver;
  std::vector<int> FreeVertices;      // free row -> vertex
  std::vector<int> FreeIndex;         // vertex -> free row, or -1
  std::vector<int> ConstraintOffsets; // CSR over vertices: the features constraining each vertex
  std::vector<int> ConstraintFeatures;
  Eigen::SparseMatrix<double> Rhs; // #free by #features: -L_FC g_C for every feature
  double FactorTime = 0.0;
  mutable Eigen::MatrixXd B, X; // workspace of solve()
};

} // namespace tqm

#endif
