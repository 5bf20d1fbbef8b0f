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
  this->SiteFields.resize(0, 0);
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
  // becomes h - Y C^-1 h_{S2}, and the function of new site s is Y C^-1 e_s: a product of #free x
  // |S2| x #functions, so all rounds together cost what one product with every site would.
  const int known = static_cast<int>(this->Sites.size());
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
    const auto knownFields = this->SiteFields.leftCols(known);
    if (known > 0)
    {
      const std::vector<int> knownSites(sites.begin(), sites.begin() + known);
      Y.noalias() -= knownFields * rowsAt(Y, knownSites);
    }
    const Eigen::LDLT<Eigen::MatrixXd> C(rowsAt(Y, added));
    if (C.info() != Eigen::Success || !C.isPositive())
    {
      return Status::Error("the added sites make a singular system");
    }
    const Eigen::MatrixXd firstAtAdded = C.solve(rowsAt(this->Fields, added));
    const Eigen::MatrixXd knownAtAdded = C.solve(rowsAt(knownFields, added));
    this->Fields.noalias() -= Y * firstAtAdded;
    if (this->SiteFields.cols() < m)
    {
      // Spare columns, so that growing rarely copies.
      Eigen::MatrixXd grown(this->Fields.rows(), std::max(2 * known, m + 8));
      grown.leftCols(known) = this->SiteFields.leftCols(known);
      this->SiteFields.swap(grown);
    }
    this->SiteFields.leftCols(known).noalias() -= Y * knownAtAdded;
    this->SiteFields.middleCols(known, a) = Y * C.solve(Eigen::MatrixXd::Identity(a, a));
    this->Sites = sites;
  }

  // Reduced in feature order for the tie rule: first sites, added sites, the rest.
  const std::vector<int>& freeVertices = this->Solver->freeVertices();
  HarmonicArgmax argmax(static_cast<int>(features.VertexFeature.size()), freeVertices);
  const auto reduce = [&](const Eigen::MatrixXd& fields, int first, int count, int feature)
  {
    for (int k = 0; k < count; ++k)
    {
      argmax.add(feature + k, fields.col(first + k).data());
    }
  };
  reduce(this->Fields, 0, s0, 0);
  reduce(this->SiteFields, 0, m, s0);
  reduce(this->Fields, s0, k0 - s0, s0 + m);
  result = HarmonicCellDecompositionResult();
  argmax.finish(features, result.Label, result.Max);
  result.Backend = this->Solver->backend();
  result.SolveSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status();
}

} // namespace tqm
