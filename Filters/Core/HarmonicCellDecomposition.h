// HarmonicCellDecomposition: the cell decomposition of a surface by harmonic functions (paper
// section 4.1).
//
// Vertex v gets the label argmax_i h_i(v), i over all features. Values within 1e-10 of each other
// are a tie, and ties go to the smallest feature index, so the labels depend neither on evaluation
// order nor on the solver's rounding (symmetric models have exactly equal functions). Vertices of a
// feature keep that feature's label (at a shared curve endpoint: the smallest of the features
// sharing it). Cell i is the set of vertices labelled i with the edges and faces they span.
//
// The functions are computed block by block (HarmonicSolver) and reduced on the fly, so only the
// labels and the maximum are kept unless all fields are asked for.
#ifndef tqm_HarmonicCellDecomposition_h
#define tqm_HarmonicCellDecomposition_h

#include "CotangentLaplacian.h"
#include "FeatureSet.h"
#include "HarmonicSolver.h"
#include "PositiveDefiniteSolver.h"
#include "ProgressCallback.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace tqm
{

struct HarmonicCellDecompositionOptions
{
  CotangentLaplacianOptions Laplacian;
  PositiveDefiniteSolver::Backend Backend = PositiveDefiniteSolver::Backend::Automatic;
  /// Right-hand sides per solve, bounding memory at #V * BlockSize doubles; 0: the solver's
  /// preferred block (PositiveDefiniteSolver::preferredBlockSize). Default: 0.
  int BlockSize = 0;
  /// Keep every harmonic function (#V by #features) for inspection. Default: false.
  bool KeepFields = false;
};

struct HarmonicCellDecompositionResult
{
  std::vector<int> Label;  ///< #V: the feature whose function is largest
  std::vector<double> Max; ///< #V: the largest value, in [0, 1] (within 1e-10 of the label's)
  Eigen::MatrixXd Fields;  ///< #V by #features when KeepFields, else empty
  std::vector<int> DegenerateFaces; ///< faces ignored by the Laplacian (zero area)
  PositiveDefiniteSolver::Backend Backend = PositiveDefiniteSolver::Backend::Automatic;
  double LaplacianSeconds = 0.0;
  double FactorSeconds = 0.0;
  double SolveSeconds = 0.0;
};

/// Computes the harmonic cell decomposition.
/// @param[in] mesh  the surface
/// @param[in] features  resolved features (buildFeatureSet)
/// @param[in] options  see HarmonicCellDecompositionOptions
/// @param[out] result  labels, maxima, optionally all fields, timings
/// @param[in] progress  called between blocks; may be empty
Status harmonicCellDecomposition(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const HarmonicCellDecompositionOptions& options,
  HarmonicCellDecompositionResult& result,
  const ProgressCallback& progress = ProgressCallback());

/// The same with a caller's solver, which stays factored for further solves
/// (IncrementalHarmonicDecomposition), and optionally every function at the free vertices.
/// @param[in,out] solver  factored here (its Backend is used, not options.Backend)
/// @param[out] freeFields  #free by #features (rows in solver.freeVertices() order); may be null
Status harmonicCellDecomposition(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const HarmonicCellDecompositionOptions& options,
  HarmonicSolver& solver,
  Eigen::MatrixXd* freeFields,
  HarmonicCellDecompositionResult& result,
  const ProgressCallback& progress = ProgressCallback());

} // namespace tqm

#endif
