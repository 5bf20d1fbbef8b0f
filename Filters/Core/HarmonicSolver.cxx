#include "HarmonicSolver.h"

#include <chrono>

namespace tqm
{

HarmonicSolver::HarmonicSolver(PositiveDefiniteSolver::Backend backend)
  : Solver(backend)
{
}

Status HarmonicSolver::precompute(const Eigen::SparseMatrix<double>& L, const FeatureSet& features)
{
  const int nv = static_cast<int>(L.rows());
  const int nf = features.size();

  // Which features constrain each vertex (more than one only at shared curve endpoints).
  std::vector<int> count(nv, 0);
  for (const Feature& f : features.Features)
  {
    for (int v : f.Vertices)
    {
      ++count[v];
    }
  }
  this->ConstraintOffsets.assign(nv + 1, 0);
  for (int v = 0; v < nv; ++v)
  {
    this->ConstraintOffsets[v + 1] = this->ConstraintOffsets[v] + count[v];
  }
  this->ConstraintFeatures.resize(this->ConstraintOffsets[nv]);
  std::vector<int> fill(this->ConstraintOffsets.begin(), this->ConstraintOffsets.end() - 1);
  for (int i = 0; i < nf; ++i)
  {
    for (int v : features.Features[i].Vertices)
    {
      this->ConstraintFeatures[fill[v]++] = i;
    }
  }

  std::vector<int>& freeIndex = this->FreeIndex;
  freeIndex.assign(nv, -1);
  this->FreeVertices.clear();
  for (int v = 0; v < nv; ++v)
  {
    if (count[v] == 0)
    {
      freeIndex[v] = static_cast<int>(this->FreeVertices.size());
      this->FreeVertices.push_back(v);
    }
  }
  const int nfree = this->freeVertexCount();

  // L_FF (lower triangle) and the right-hand sides -L_FC g_C, read column by column. Free indices
  // keep the vertex order, so L_FF's columns come out sorted and are stored directly.
  Eigen::SparseMatrix<double> A(nfree, nfree);
  A.reserve(L.nonZeros());
  std::vector<Eigen::Triplet<double>> rhs;
  for (int col = 0; col < L.outerSize(); ++col)
  {
    const int fc = freeIndex[col];
    if (fc >= 0)
    {
      A.startVec(fc);
    }
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, col); it; ++it)
    {
      const int fr = freeIndex[it.row()];
      if (fr < 0)
      {
        continue;
      }
      if (fc >= 0)
      {
        if (fr >= fc)
        {
          A.insertBack(fr, fc) = it.value();
        }
        continue;
      }
      const double share = 1.0 / count[col];
      for (int k = this->ConstraintOffsets[col]; k < this->ConstraintOffsets[col + 1]; ++k)
      {
        rhs.emplace_back(fr, this->ConstraintFeatures[k], -it.value() * share);
      }
    }
  }
  A.finalize();
  this->Rhs.resize(nfree, nf);
  this->Rhs.setFromTriplets(rhs.begin(), rhs.end());

  const auto start = std::chrono::steady_clock::now();
  Status st = nfree > 0 ? this->Solver.factor(A) : Status();
  this->FactorTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!st)
  {
    return Status::Error(
      "the Laplacian of the free vertices could not be factored (" + st.message() + ")");
  }
  return Status();
}

void HarmonicSolver::releaseWorkspace() const
{
  this->B.resize(0, 0);
  this->X.resize(0, 0);
  this->Solver.releaseWorkspace();
}

Status HarmonicSolver::solveUnitSources(const std::vector<int>& vertices, Eigen::MatrixXd& X) const
{
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(this->freeVertexCount(), vertices.size());
  for (size_t k = 0; k < vertices.size(); ++k)
  {
    const int i = this->FreeIndex[vertices[k]];
    if (i < 0)
    {
      return Status::Error("vertex " + std::to_string(vertices[k]) + " is not free");
    }
    E(i, static_cast<Eigen::Index>(k)) = 1.0;
  }
  return this->Solver.solve(E, X);
}

Status HarmonicSolver::solve(int first, int count, Eigen::MatrixXd& H) const
{
  const int nv = static_cast<int>(this->ConstraintOffsets.size()) - 1;
  H.setZero(nv, count);
  for (int v = 0; v < nv; ++v)
  {
    const int b = this->ConstraintOffsets[v];
    const int e = this->ConstraintOffsets[v + 1];
    for (int k = b; k < e; ++k)
    {
      const int column = this->ConstraintFeatures[k] - first;
      if (column >= 0 && column < count)
      {
        H(v, column) = 1.0 / (e - b);
      }
    }
  }
  if (this->FreeVertices.empty())
  {
    return Status();
  }
  this->B = this->Rhs.middleCols(first, count);
  if (Status st = this->Solver.solve(this->B, this->X); !st)
  {
    return st;
  }
  for (int k = 0; k < count; ++k)
  {
    for (int i = 0; i < this->freeVertexCount(); ++i)
    {
      H(this->FreeVertices[i], k) = this->X(i, k);
    }
  }
  return Status();
}

} // namespace tqm
