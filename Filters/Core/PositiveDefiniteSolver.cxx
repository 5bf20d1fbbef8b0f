#include "PositiveDefiniteSolver.h"

#include <Eigen/SparseCholesky>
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
class CholmodSolver : public Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>
{
public:
  ~CholmodSolver() { this->releaseWorkspace(); }

  bool solveInto(const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
  {
    cholmod_common& common = this->cholmod();
    cholmod_dense b = Eigen::viewAsCholmod(const_cast<Eigen::MatrixXd&>(B));
    if (!cholmod_solve2(CHOLMOD_A,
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

  void releaseWorkspace()
  {
    cholmod_free_dense(&this->Result, &this->cholmod());
    cholmod_free_dense(&this->Y, &this->cholmod());
    cholmod_free_dense(&this->E, &this->cholmod());
  }

private:
  cholmod_dense* Result = nullptr;
  cholmod_dense* Y = nullptr;
  cholmod_dense* E = nullptr;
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
