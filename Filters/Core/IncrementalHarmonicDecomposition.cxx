#include "IncrementalHarmonicDecomposition.h"

#include "HarmonicArgmax.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <chrono>

namespace tqm
{

Status IncrementalHarmonicDecomposition::initialize(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const HarmonicCellDecompositionOptions& options,
  HarmonicCellDecompositionResult& result)
{
  this->Solver = std::make_unique<HarmonicSolver>(options.Backend);
  this->First = features;
  this->Sites.clear();
  this->Z.resize(0, 0);
  return harmonicCellDecomposition(
    mesh, features, options, *this->Solver, &this->FirstFields, result);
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

  // New columns of Z, one solve per new site; Z keeps spare columns, so growing it rarely copies.
  const int known = static_cast<int>(this->Sites.size());
  if (m > known)
  {
    const std::vector<int> added(sites.begin() + known, sites.end());
    Eigen::MatrixXd X;
    if (Status st = this->Solver->solveUnitSources(added, X); !st)
    {
      return st;
    }
    if (this->Z.cols() < m)
    {
      Eigen::MatrixXd grown(X.rows(), std::max<Eigen::Index>(2 * this->Z.cols(), m + 8));
      grown.leftCols(known) = this->Z.leftCols(known);
      this->Z.swap(grown);
    }
    this->Z.middleCols(known, m - known) = X;
    this->Sites = sites;
  }
  const auto Z = this->Z.leftCols(m);
  Eigen::MatrixXd ZSS(m, m);
  for (int r = 0; r < m; ++r)
  {
    ZSS.row(r) = Z.row(this->Solver->freeIndex(sites[r]));
  }
  const Eigen::LDLT<Eigen::MatrixXd> inverse(ZSS);
  if (inverse.info() != Eigen::Success || !inverse.isPositive())
  {
    return Status::Error("the added sites make a singular system");
  }

  // The corrected functions, a block of columns at a time (bounded memory), reduced on the fly in
  // feature order for the tie rule: first sites, added sites, the rest.
  const std::vector<int>& freeVertices = this->Solver->freeVertices();
  HarmonicArgmax argmax(static_cast<int>(features.VertexFeature.size()));
  Eigen::MatrixXd firstAtSites(m, k0);
  for (int r = 0; r < m; ++r)
  {
    firstAtSites.row(r) = this->FirstFields.row(this->Solver->freeIndex(sites[r]));
  }
  const Eigen::MatrixXd oldWeights = inverse.solve(firstAtSites); // m by k0
  const Eigen::MatrixXd addedWeights = inverse.solve(Eigen::MatrixXd::Identity(m, m));
  constexpr int block = 16;
  const auto reduce = [&](int first, int count, int feature, bool added)
  {
    for (int j = first; j < first + count; j += block)
    {
      const int c = std::min(block, first + count - j);
      auto H = this->Block.leftCols(c);
      if (added)
      {
        H.noalias() = Z * addedWeights.middleCols(j, c);
      }
      else
      {
        H = this->FirstFields.middleCols(j, c);
        H.noalias() -= Z * oldWeights.middleCols(j, c);
      }
      for (int k = 0; k < c; ++k)
      {
        argmax.add(feature + (j - first) + k, H.col(k).data(), freeVertices);
      }
    }
  };
  this->Block.resize(this->FirstFields.rows(), block);
  reduce(0, s0, 0, false);
  reduce(0, m, s0, true);
  reduce(s0, k0 - s0, s0 + m, false);
  result = HarmonicCellDecompositionResult();
  argmax.finish(features, result.Label, result.Max);
  result.Backend = this->Solver->backend();
  result.SolveSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status();
}

} // namespace tqm
