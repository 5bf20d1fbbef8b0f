#include "PositiveDefiniteSolver.h"

#include <Eigen/SparseCholesky>
#ifdef TQM_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace tqm
{

struct PositiveDefiniteSolver::Internals
{
  Backend Requested = Backend::Automatic;
  Backend Used = Backend::EigenSimplicial;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> Eigen;
#ifdef TQM_HAVE_CHOLMOD
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> Cholmod;
#endif
  bool Factored = false;
};

PositiveDefiniteSolver::PositiveDefiniteSolver(Backend backend)
  : Impl(new Internals)
{
  this->Impl->Requested = backend;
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
  if (!haveCholmod() && d.Used != Backend::EigenSimplicial)
  {
    d.Used = Backend::EigenSimplicial;
  }
#ifdef TQM_HAVE_CHOLMOD
  if (d.Used != Backend::EigenSimplicial)
  {
    switch (d.Used)
    {
      case Backend::CholmodSimplicial:
        d.Cholmod.setMode(Eigen::CholmodSimplicialLLt);
        break;
      case Backend::CholmodSupernodal:
        d.Cholmod.setMode(Eigen::CholmodSupernodalLLt);
        break;
      default:
        d.Cholmod.setMode(Eigen::CholmodAuto);
        break;
    }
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
  const Internals& d = *this->Impl;
  if (!d.Factored)
  {
    return Status::Error("solve() called without a successful factor()");
  }
#ifdef TQM_HAVE_CHOLMOD
  if (d.Used != Backend::EigenSimplicial)
  {
    X = d.Cholmod.solve(B);
    return d.Cholmod.info() == Eigen::Success ? Status() : Status::Error("CHOLMOD solve failed");
  }
#endif
  X = d.Eigen.solve(B);
  return d.Eigen.info() == Eigen::Success ? Status() : Status::Error("the solve failed");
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
