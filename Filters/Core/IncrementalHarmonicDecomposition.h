// IncrementalHarmonicDecomposition: the harmonic cell decomposition again after sites are added,
// without a new factorization.
//
// Adding sites only adds Dirichlet vertices S to the problem the first decomposition factored. With
// A = L_FF of the first problem and Z = A^-1 E_S (one solve per added site, kept from round to
// round), the functions of the larger problem are exact corrections of the first ones:
//  - an old feature's function h becomes h - Z Z_SS^-1 h_S (zero on S, harmonic elsewhere),
//  - the function of added site s is Z Z_SS^-1 e_s (one at s, zero on the other sites),
// where Z_SS is the small positive definite block of Z at S. A round then costs one solve per new
// site and a dense product of #free x |S| x #features, instead of a factorization and a solve per
// feature. The labels are those harmonicCellDecomposition gives for the larger feature set (the
// same tie rule, HarmonicArgmax), up to rounding.
//
// Memory: the first functions at the free vertices (#V x #features doubles), Z (#V x |S|) and a
// block of 16 functions.
#ifndef tqm_IncrementalHarmonicDecomposition_h
#define tqm_IncrementalHarmonicDecomposition_h

#include "HarmonicCellDecomposition.h"
#include "HarmonicSolver.h"

#include <memory>

namespace tqm
{

class IncrementalHarmonicDecomposition
{
public:
  /// Stage 1 for the first features, keeping what later updates need.
  Status initialize(const SurfaceMesh& mesh,
    const FeatureSet& features,
    const HarmonicCellDecompositionOptions& options,
    HarmonicCellDecompositionResult& result);

  /// Stage 1 for `features`, which must be the first features with `sites` added as sites after
  /// the first ones' sites (as buildFeatureSet numbers them); fails otherwise, and when a site is
  /// not a free vertex of the first problem.
  Status update(const FeatureSet& features,
    const std::vector<int>& sites,
    HarmonicCellDecompositionResult& result);

private:
  std::unique_ptr<HarmonicSolver> Solver;
  FeatureSet First;
  Eigen::MatrixXd FirstFields; ///< #free by #first features
  std::vector<int> Sites;      ///< added sites with a column in Z, in order
  Eigen::MatrixXd Z;           ///< #free by at least Sites.size() (spare columns unused)
  Eigen::MatrixXd Block;       ///< workspace: a block of corrected functions
};

} // namespace tqm

#endif
