#include "IncrementalHarmonicDecomposition.h"

#include "HarmonicArgmax.h"

#include <Eigen/Cholesky>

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

  // New columns of Z, one solve per new site.
  if (m > static_cast<int>(this->Sites.size()))
  {
    const std::vector<int> added(sites.begin() + this->Sites.size(), sites.end());
    Eigen::MatrixXd X;
    if (Status st = this->Solver->solveUnitSources(added, X); !st)
    {
      return st;
    }
    Eigen::MatrixXd grown(X.rows(), m);
    grown << this->Z, X;
    this->Z.swap(grown);
    this->Sites = sites;
  }
  Eigen::MatrixXd ZSS(m, m);
  for (int r = 0; r < m; ++r)
  {
    ZSS.row(r) = this->Z.row(this->Solver->freeIndex(sites[r]));
  }
  const Eigen::LDLT<Eigen::MatrixXd> inverse(ZSS);
  if (inverse.info() != Eigen::Success || !inverse.isPositive())
  {
    return Status::Error("the added sites make a singular system");
  }

  const std::vector<int>& freeVertices = this->Solver->freeVertices();
  const int nv = static_cast<int>(features.VertexFeature.size());
  HarmonicArgmax argmax(nv);
  Eigen::MatrixXd firstAtSites(m, k0);
  for (int r = 0; r < m; ++r)
  {
    firstAtSites.row(r) = this->FirstFields.row(this->Solver->freeIndex(sites[r]));
  }
  const Eigen::MatrixXd corrected =
    this->FirstFields - this->Z * inverse.solve(firstAtSites); // old features
  const Eigen::MatrixXd added =
    this->Z * inverse.solve(Eigen::MatrixXd::Identity(m, m)); // added sites
  // In feature order, for the tie rule: first sites, added sites, the rest.
  for (int i = 0; i < s0; ++i)
  {
    argmax.add(i, corrected.col(i).data(), freeVertices);
  }
  for (int t = 0; t < m; ++t)
  {
    argmax.add(s0 + t, added.col(t).data(), freeVertices);
  }
  for (int i = s0; i < k0; ++i)
  {
    argmax.add(i + m, corrected.col(i).data(), freeVertices);
  }
  result = HarmonicCellDecompositionResult();
  argmax.finish(features, result.Label, result.Max);
  result.Backend = this->Solver->backend();
  result.SolveSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status();
}

} // namespace tqm
