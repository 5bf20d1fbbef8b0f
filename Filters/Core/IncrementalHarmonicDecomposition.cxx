#include "IncrementalHarmonicDecomposition.h"

#include "HarmonicArgmax.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <chrono>
#include <limits>

namespace tqm
{
namespace
{
/// Makes room for `needed` columns in M (#rows rows), keeping its first `kept`; the room at least
/// doubles, so that growing rarely copies.
template<typename Matrix>
void reserveColumns(Matrix& M, Eigen::Index rows, Eigen::Index needed, Eigen::Index kept)
{
  if (M.cols() >= needed && M.rows() == rows)
  {
    return;
  }
  Matrix grown(rows, std::max(M.rows() == rows ? 2 * M.cols() : 0, needed + 8));
  if (kept > 0)
  {
    grown.leftCols(kept) = M.leftCols(kept);
  }
  M.swap(grown);
}
} // namespace

Status IncrementalHarmonicDecomposition::initialize(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const HarmonicCellDecompositionOptions& options,
  HarmonicCellDecompositionResult& result)
{
  this->Solver = std::make_unique<HarmonicSolver>(options.Backend);
  this->First = features;
  this->Sites.clear();
  this->SiteFields.clear();
  this->Directions.clear();
  this->Weights.resize(0, 0);
  this->LabelColumn.clear();
  return harmonicCellDecomposition(mesh, features, options, *this->Solver, &this->Fields, result);
}

Status IncrementalHarmonicDecomposition::update(const FeatureSet& features,
  const std::vector<int>& sites,
  HarmonicCellDecompositionResult& result)
{
  if (!this->Solver)
  {
    return Status::Error("not initialized");
  }
  const auto start = std::chrono::steady_clock::now();
  const int s0 = this->First.siteCount(), k0 = this->First.size();
  const int m = static_cast<int>(sites.size());
  // The numbering: first sites, added sites, then the first curves and boundaries.
  const auto sameAs = [&](int i, const Feature& f)
  { return features.Features[i].Kind == f.Kind && features.Features[i].Vertices == f.Vertices; };
  bool matches = features.size() == k0 + m;
  for (int i = 0; i < k0 && matches; ++i)
  {
    matches = sameAs(i < s0 ? i : i + m, this->First.Features[i]);
  }
  for (int t = 0; t < m && matches; ++t)
  {
    Feature site;
    site.Vertices = { sites[t] };
    matches = sameAs(s0 + t, site) && this->Solver->freeIndex(sites[t]) >= 0;
  }
  if (!matches || this->Sites.size() > sites.size() ||
    !std::equal(this->Sites.begin(), this->Sites.end(), sites.begin()))
  {
    return Status::Error("the features are not the first ones with sites added");
  }

  // The functions for the sites known so far are in Fields; each new round of sites S2 corrects
  // them. With z_s = A^-1 e_s (a solve), y_s = z_s - sum over known sites j of z_s(j) h_j is
  // harmonic off the features and the known sites, zero on both, and has its source at s. With Y
  // those columns and C = Y_{S2,S2} (a Schur complement: positive definite), every function h
  // becomes h - Y C^-1 h_{S2}, and the function of new site s is Y C^-1 e_s. The sites' functions
  // are rewritten (a product of #free x |S2| x #sites); the first features' are not, their
  // correction joins Directions (Y) and Weights (C^-1 h_{S2}): rewriting them was a product of
  // #free x |S2| x #first features every round, most of stage 2's harmonic time, where the labels
  // read one value per vertex.
  const int known = static_cast<int>(this->Sites.size());
  Eigen::VectorXd reach; // set when sites are added
  if (m > known)
  {
    const std::vector<int> added(sites.begin() + known, sites.end());
    const int a = m - known;
    Eigen::MatrixXd Y;
    if (Status st = this->Solver->solveUnitSources(added, Y); !st)
    {
      return st;
    }
    const auto rowsAt = [&](const auto& M, const std::vector<int>& at)
    {
      Eigen::MatrixXd R(at.size(), M.cols());
      for (size_t r = 0; r < at.size(); ++r)
      {
        R.row(r) = M.row(this->Solver->freeIndex(at[r]));
      }
      return R;
    };
    if (known > 0)
    {
      const std::vector<int> knownSites(sites.begin(), sites.begin() + known);
      this->SiteFields.subtractProductFrom(Y, rowsAt(Y, knownSites));
    }
    const Eigen::LDLT<Eigen::MatrixXd> C(rowsAt(Y, added));
    if (C.info() != Eigen::Success || !C.isPositive())
    {
      return Status::Error("the added sites make a singular system");
    }
    Eigen::MatrixXd firstAt(a, this->Fields.cols());
    for (int r = 0; r < a; ++r)
    {
      firstAt.row(r) =
        this->values(this->Solver->freeIndex(added[r])).head(this->Fields.cols()).transpose();
    }
    const Eigen::MatrixXd firstAtAdded = C.solve(firstAt);
    const Eigen::MatrixXd knownAtAdded = C.solve(rowsAt(this->SiteFields, added));
    // Every function moves by Y times its column of those, so at most by reach at each vertex.
    Eigen::VectorXd largest = firstAtAdded.cwiseAbs().rowwise().maxCoeff();
    if (known > 0)
    {
      largest = largest.cwiseMax(knownAtAdded.cwiseAbs().rowwise().maxCoeff());
    }
    reach = Y.cwiseAbs() * largest;
    reserveColumns(this->Weights, this->Fields.cols(), m, known);
    this->Weights.middleCols(known, a) = firstAtAdded.transpose();
    this->SiteFields.subtract(Y, knownAtAdded);
    this->SiteFields.append(Y * C.solve(Eigen::MatrixXd::Identity(a, a)));
    this->Directions.append(std::move(Y));
    this->Sites = sites;
  }

  const int nfree = this->Solver->freeVertexCount();
  if (static_cast<int>(this->LabelColumn.size()) != nfree)
  {
    this->labelAll(s0, m);
  }
  else if (m > known)
  {
    // A vertex keeps its label when, after the corrections, the label's function still leads
    // every other by more than the tie tolerance: the old ones moved by at most reach, the new
    // sites' values are at hand. The others are labelled anew from all their values.
    const int a = m - known, firstColumns = static_cast<int>(this->Fields.cols());
    const Eigen::MatrixXd& directions = this->Directions.lastBlock();
    const Eigen::MatrixXd& newSites = this->SiteFields.lastBlock();
    for (int i = 0; i < nfree; ++i)
    {
      const int c = this->LabelColumn[i];
      if (c < 0)
      {
        this->relabel(i, s0, m);
        continue;
      }
      // A first feature's function moved by this round's directions only (the earlier ones and
      // their weights stay); the sites' functions were rewritten.
      const double value = c >= firstColumns
        ? this->SiteFields(i, c - firstColumns)
        : this->LabelValue[i] - directions.row(i).dot(this->Weights.row(c).segment(known, a));
      double newMax = -std::numeric_limits<double>::infinity(); // (a NaN passed over)
      for (int t = 0; t < a; ++t)
      {
        newMax = std::max(newMax, newSites(i, t));
      }
      const double lead =
        std::min(this->Lead[i] + (value - this->LabelValue[i]) - reach[i], value - newMax);
      // The rounding of the products, bounded by what they sum: far below the tolerance.
      const double slack = 1e-12 + 8.0 * a * std::numeric_limits<double>::epsilon() * reach[i];
      if (lead > HarmonicArgmax::tieTolerance + slack)
      {
        this->LabelValue[i] = value;
        this->Maximum[i] = value;
        this->Lead[i] = lead;
      }
      else
      {
        this->relabel(i, s0, m);
      }
    }
  }

  std::vector<int> label(nfree);
  for (int i = 0; i < nfree; ++i)
  {
    label[i] = this->featureOf(this->LabelColumn[i], s0, m);
  }
  result = HarmonicCellDecompositionResult();
  HarmonicArgmax::scatter(features,
    static_cast<int>(features.VertexFeature.size()),
    this->Solver->freeVertices(),
    label,
    this->Maximum,
    result.Label,
    result.Max);
  result.Backend = this->Solver->backend();
  result.SolveSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status();
}

void IncrementalHarmonicDecomposition::labelAll(int firstSites, int siteCount)
{
  const int k0 = static_cast<int>(this->Fields.cols());
  const std::vector<int>& freeVertices = this->Solver->freeVertices();
  const int nfree = static_cast<int>(freeVertices.size());
  // The first features' functions as they are now, once.
  const Eigen::Index m = static_cast<Eigen::Index>(this->Sites.size());
  Eigen::MatrixXd first = this->Fields;
  this->Directions.subtractProductFrom(first, this->Weights.leftCols(m).transpose());
  const auto column = [&](int c)
  { return c < k0 ? first.col(c).data() : this->SiteFields.column(c - k0); };
  // Reduced in feature order, for the tie rule.
  HarmonicArgmax argmax(static_cast<int>(this->First.VertexFeature.size()), freeVertices);
  for (int f = 0; f < k0 + siteCount; ++f)
  {
    argmax.add(f, column(this->columnOf(f, firstSites, siteCount)));
  }
  this->LabelColumn.resize(nfree);
  this->LabelValue.resize(nfree);
  this->Maximum = argmax.maxima();
  for (int i = 0; i < nfree; ++i)
  {
    const int c = this->columnOf(argmax.labels()[i], firstSites, siteCount);
    this->LabelColumn[i] = c;
    this->LabelValue[i] = c >= 0 ? column(c)[i] : -std::numeric_limits<double>::infinity();
  }
  // The lead: the label's value over the largest other one (column by column, as the functions are
  // stored; relabel() reads one vertex's row).
  std::vector<double> other(nfree, -std::numeric_limits<double>::infinity());
  for (int c = 0; c < k0 + siteCount; ++c)
  {
    const double* columnValues = column(c);
    for (int i = 0; i < nfree; ++i)
    {
      if (c != this->LabelColumn[i])
      {
        other[i] = std::max(other[i], columnValues[i]);
      }
    }
  }
  this->Lead.resize(nfree);
  for (int i = 0; i < nfree; ++i)
  {
    this->Lead[i] = this->LabelValue[i] - other[i];
  }
}

Eigen::VectorXd IncrementalHarmonicDecomposition::values(int i) const
{
  const Eigen::Index k0 = this->Fields.cols(), m = static_cast<Eigen::Index>(this->Sites.size());
  Eigen::VectorXd all(k0 + m);
  all.head(k0) = this->Fields.row(i).transpose();
  if (m > 0)
  {
    // The row gathered from the blocks first: a product per block cost more than the copy.
    all.head(k0).noalias() -= this->Weights.leftCols(m) * this->Directions.row(i).transpose();
    all.tail(m) = this->SiteFields.row(i).transpose();
  }
  return all;
}

void IncrementalHarmonicDecomposition::relabel(int i, int firstSites, int siteCount)
{
  const int k0 = static_cast<int>(this->Fields.cols());
  const Eigen::VectorXd value = this->values(i);
  // HarmonicArgmax's rule, for one vertex, in feature order (labels as columns).
  int best = -1;
  double bestValue = -1.0, max = -1.0;
  for (int f = 0; f < k0 + siteCount; ++f)
  {
    const int c = this->columnOf(f, firstSites, siteCount);
    HarmonicArgmax::take(c, value[c], best, bestValue, max);
  }
  double other = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < k0 + siteCount; ++c)
  {
    if (c != best)
    {
      other = std::max(other, value[c]);
    }
  }
  this->LabelColumn[i] = best;
  this->LabelValue[i] = bestValue;
  this->Maximum[i] = max;
  this->Lead[i] = best >= 0 ? bestValue - other : -std::numeric_limits<double>::infinity();
}

} // namespace tqm
