#include "PositiveDefiniteSolver.h"

#include <Eigen/SparseCholesky>

#include <vector>
#ifdef TQM_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace tqm
{

#ifdef TQM_HAVE_CHOLMOD
namespace
{
/// Eigen's CHOLMOD wrapper analyses and factors; repeated solves go through cholmod_solve2, which
/// reuses its result and workspace, so that solving block after block does not allocate (large
/// allocations are fresh pages each time, and faulting them in cost as much as the solves).
///
/// With a simplicial LL' factor, each right-hand side is solved forward only where L \ b can be
/// nonzero, the reach of its pattern in L's elimination tree (cholmod_solve2 with a Bset), and
/// then all backward as a dense block: the harmonic functions' right-hand sides have few nonzeros
/// (the neighbours of one feature's vertices), and a unit source's forward solve walks one path
/// of the tree rather than every column of L. The forward pass does the same arithmetic on the
/// entries it reaches as the dense one (the others stay exact zeros), in the tree's order rather
/// than the columns'.
class CholmodSolver : public Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>
{
public:
  ~CholmodSolver() { this->releaseWorkspace(); }

  bool solveInto(const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
  {
    const cholmod_factor* L = this->m_cholmodFactor;
    if (L->is_super || !L->is_ll || B.rows() != static_cast<Eigen::Index>(L->n))
    {
      return this->solveDense(CHOLMOD_A, B, X); // (which refuses a B of the wrong size)
    }
    const Eigen::Index n = B.rows();
    const int* perm = static_cast<const int*>(L->Perm);
    if (static_cast<Eigen::Index>(this->Inverse.size()) != n)
    {
      this->Inverse.resize(n);
      for (Eigen::Index k = 0; k < n; ++k)
      {
        this->Inverse[perm ? perm[k] : k] = static_cast<int>(k);
      }
    }
    // Forward, column by column: P b onto its pattern, then L \ (P b) on the pattern's reach.
    this->Forward.setZero(n, B.cols());
    for (Eigen::Index k = 0; k < B.cols(); ++k)
    {
      if (!this->forwardSparse(B.col(k), this->Forward.col(k)))
      {
        return false;
      }
    }
    Eigen::MatrixXd Z;
    if (!this->solveDense(CHOLMOD_Lt, this->Forward, Z))
    {
      return false;
    }
    X.resize(n, B.cols());
    for (Eigen::Index j = 0; j < n; ++j)
    {
      X.row(perm ? perm[j] : j) = Z.row(j);
    }
    return true;
  }

  void releaseWorkspace()
  {
    cholmod_common* common = &this->cholmod();
    for (cholmod_dense** d :
      { &this->Result, &this->Y, &this->E, &this->SparseX, &this->SparseY, &this->Rhs })
    {
      cholmod_free_dense(d, common);
    }
    cholmod_free_sparse(&this->Pattern, common);
    cholmod_free_sparse(&this->Reach, common);
    this->Inverse.clear();
    this->Forward.resize(0, 0);
  }

private:
  /// X = the solution of system `sys` (CHOLMOD_A, CHOLMOD_Lt) for B, dense.
  bool solveDense(int sys, const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
  {
    cholmod_common& common = this->cholmod();
    cholmod_dense b = Eigen::viewAsCholmod(const_cast<Eigen::MatrixXd&>(B));
    if (!cholmod_solve2(sys,
          this->m_cholmodFactor,
          &b,
          nullptr,
          &this->Result,
          nullptr,
          &this->Y,
          &this->E,
          &common))
    {
      return false;
    }
    X = Eigen::Map<const Eigen::MatrixXd>(
      static_cast<const double*>(this->Result->x), B.rows(), B.cols());
    return true;
  }

  /// y = L \ (P b), computed on the reach of b's pattern only (y is zero elsewhere).
  bool forwardSparse(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> y)
  {
    cholmod_common* common = &this->cholmod();
    const Eigen::Index n = b.size();
    if (!this->Pattern)
    {
      this->Pattern = cholmod_allocate_sparse(n, 1, n, false, true, 0, CHOLMOD_PATTERN, common);
    }
    if (!this->Rhs)
    {
      this->Rhs = cholmod_allocate_dense(n, 1, n, CHOLMOD_REAL, common);
    }
    if (!this->Pattern || !this->Rhs)
    {
      return false; // out of memory
    }
    int* rows = static_cast<int*>(this->Pattern->i);
    double* values = static_cast<double*>(this->Rhs->x);
    int count = 0;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (b[i] != 0.0)
      {
        rows[count++] = this->Inverse[i];
        values[this->Inverse[i]] = b[i];
      }
    }
    static_cast<int*>(this->Pattern->p)[0] = 0;
    static_cast<int*>(this->Pattern->p)[1] = count;
    if (count == 0)
    {
      return true;
    }
    if (!cholmod_solve2(CHOLMOD_L,
          this->m_cholmodFactor,
          this->Rhs,
          this->Pattern,
          &this->SparseX,
          &this->Reach,
          &this->SparseY,
          nullptr,
          common))
    {
      return false;
    }
    for (int p = 0; p < count; ++p)
    {
      values[rows[p]] = 0.0; // unread outside the pattern, but left clean
    }
    const int* reached = static_cast<const int*>(this->Reach->i);
    const int reachCount = static_cast<const int*>(this->Reach->p)[1];
    const double* x = static_cast<const double*>(this->SparseX->x);
    for (int p = 0; p < reachCount; ++p)
    {
      y[reached[p]] = x[reached[p]];
    }
    return true;
  }

  cholmod_dense* Result = nullptr;
  cholmod_dense* Y = nullptr;
  cholmod_dense* E = nullptr;
  // The sparse forward solves': the right-hand side and its pattern (permuted), the solution
  // and its pattern, workspace; the inverse of L's permutation.
  cholmod_dense* Rhs = nullptr;
  cholmod_sparse* Pattern = nullptr;
  cholmod_dense* SparseX = nullptr;
  cholmod_sparse* Reach = nullptr;
  cholmod_dense* SparseY = nullptr;
  std::vector<int> Inverse;
  Eigen::MatrixXd Forward;
};
} // namespace
#endif

struct PositiveDefiniteSolver::Internals
{
  Backend Requested = Backend::Automatic;
  Backend Used = Backend::EigenSimplicial;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> Eigen;
#ifdef TQM_HAVE_CHOLMOD
  CholmodSolver Cholmod;
#endif
  bool Factored = false;
};

PositiveDefiniteSolver::PositiveDefiniteSolver(Backend backend)
  : Impl(new Internals)
{
  this->Impl->Requested = backend;
#ifdef TQM_HAVE_CHOLMOD
  this->Impl->Cholmod.cholmod().print = 0; // failures are reported through Status, not on stdout
#endif
}

PositiveDefiniteSolver::~PositiveDefiniteSolver() = default;

bool PositiveDefiniteSolver::haveCholmod()
{
#ifdef TQM_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

void PositiveDefiniteSolver::releaseWorkspace() const
{
#ifdef TQM_HAVE_CHOLMOD
  this->Impl->Cholmod.releaseWorkspace();
#endif
}

PositiveDefiniteSolver::Backend PositiveDefiniteSolver::backend() const
{
  return this->Impl->Used;
}

Status PositiveDefiniteSolver::factor(const Eigen::SparseMatrix<double>& A)
{
  Internals& d = *this->Impl;
  d.Factored = false;
  d.Used = d.Requested;
  if (d.Used == Backend::Automatic)
  {
    // Measured (Utilities/Benchmarks, cotangent Laplacians, 80 right-hand sides): simplicial is
    // about twice as fast at 26K unknowns, supernodal with OpenBLAS twice as fast at 290K; they
    // cross near 50K.
    d.Used = A.rows() < 50000 ? Backend::CholmodSimplicial : Backend::CholmodSupernodal;
  }
  if (!haveCholmod())
  {
    d.Used = Backend::EigenSimplicial;
  }
#ifdef TQM_HAVE_CHOLMOD
  if (d.Used != Backend::EigenSimplicial)
  {
    d.Cholmod.setMode(d.Used == Backend::CholmodSimplicial ? Eigen::CholmodSimplicialLLt
                                                           : Eigen::CholmodSupernodalLLt);
    d.Cholmod.releaseWorkspace(); // sized, and permuted, for the factor before
    d.Cholmod.compute(A);
    if (d.Cholmod.info() != Eigen::Success)
    {
      return Status::Error("CHOLMOD could not factor the matrix: it is not positive definite");
    }
    d.Factored = true;
    return Status();
  }
#endif
  d.Eigen.compute(A);
  if (d.Eigen.info() != Eigen::Success || (d.Eigen.vectorD().array() <= 0.0).any())
  {
    return Status::Error("the matrix is not positive definite");
  }
  d.Factored = true;
  return Status();
}

Status PositiveDefiniteSolver::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
{
  Internals& d = *this->Impl;
  if (!d.Factored)
  {
    return Status::Error("solve() called without a successful factor()");
  }
#ifdef TQM_HAVE_CHOLMOD
  if (d.Used != Backend::EigenSimplicial)
  {
    return d.Cholmod.solveInto(B, X) ? Status() : Status::Error("CHOLMOD solve failed");
  }
#endif
  X = d.Eigen.solve(B);
  return d.Eigen.info() == Eigen::Success ? Status() : Status::Error("the solve failed");
}

int PositiveDefiniteSolver::preferredBlockSize() const
{
  return this->Impl->Used == Backend::CholmodSupernodal ? 16 : 4;
}

const char* toString(PositiveDefiniteSolver::Backend backend)
{
  switch (backend)
  {
    case PositiveDefiniteSolver::Backend::Automatic:
      return "automatic";
    case PositiveDefiniteSolver::Backend::CholmodSimplicial:
      return "cholmod-simplicial";
    case PositiveDefiniteSolver::Backend::CholmodSupernodal:
      return "cholmod-supernodal";
    case PositiveDefiniteSolver::Backend::EigenSimplicial:
      return "eigen-simplicial";
  }
  return "unknown";
}

} // namespace tqm
