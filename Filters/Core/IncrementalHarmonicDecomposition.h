// IncrementalHarmonicDecomposition: the harmonic cell decomposition again after sites are added,
// without a new factorization.
//
// Adding sites only adds Dirichlet vertices to the problem the first decomposition factored, so
// the functions of the larger problem are exact corrections of the ones before: a round of new
// sites S costs one solve per site and a dense product of #free x |S| x #added sites (see update),
// instead of a factorization and a solve per feature. The first features' functions are not
// rewritten: they stay as solved, with the corrections kept as a low-rank term (the added
// sites' directions times a weight per function), evaluated only where a value is read. The
// labels are found again only where the round's corrections could change them (a bound on how
// far they move each function), not by an argmax over every function at every vertex. They are
// those harmonicCellDecomposition gives for the larger feature set (the same tie rule,
// HarmonicArgmax), up to rounding.
//
// Memory: every function at the free vertices, and the corrections' directions: #free x
// (#first features + twice #added sites) doubles.
#ifndef tqm_IncrementalHarmonicDecomposition_h
#define tqm_IncrementalHarmonicDecomposition_h

#include "ColumnBlocks.h"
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
  std::vector<int> Sites; ///< the added sites the functions are for, in order
  /// The functions of the first features as the first solve gave them (#free by #first
  /// features), and of the added sites (#free by Sites.size(), a block of columns a round), with
  /// the first features and Sites as Dirichlet vertices.
  Eigen::MatrixXd Fields;
  ColumnBlocks SiteFields;
  /// The first features' functions now: Fields minus Directions times Weights transposed (the
  /// first Sites.size() columns of Weights). Directions (#free rows) gets a block of columns a
  /// round, as SiteFields; Weights (#first features rows, small) is row-major, one function's
  /// coefficients contiguous, with spare columns to grow into.
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  ColumnBlocks Directions;
  RowMajorMatrix Weights;
  /// Per free vertex, from the last update (empty: none since initialize): its label as a column
  /// (Fields' columns, then SiteFields' after them; -1 where no value is a number), that function's
  /// value, the largest value (for the result), and a lower bound on the label's lead over every
  /// other function. A round re-examines only the vertices whose lead its corrections could
  /// overturn.
  std::vector<int> LabelColumn;
  std::vector<double> LabelValue, Maximum, Lead;

  /// Every column's value at free vertex i.
  Eigen::VectorXd values(int i) const;
  /// The column of feature f, and back. Features are numbered first sites, added sites, then
  /// the first curves and boundaries; -1 (no label) stays -1.
  int columnOf(int f, int firstSites, int siteCount) const
  {
    const int k0 = static_cast<int>(this->Fields.cols());
    return f < firstSites ? f : (f < firstSites + siteCount ? k0 + f - firstSites : f - siteCount);
  }
  int featureOf(int c, int firstSites, int siteCount) const
  {
    const int k0 = static_cast<int>(this->Fields.cols());
    return c < firstSites ? c : (c < k0 ? c + siteCount : firstSites + c - k0);
  }
  /// Labels every free vertex anew, function by function (as harmonicCellDecomposition does).
  void labelAll(int firstSites, int siteCount);
  /// Labels free vertex i anew from all its values (the same rule, HarmonicArgmax).
  void relabel(int i, int firstSites, int siteCount);
};

} // namespace tqm

#endif
