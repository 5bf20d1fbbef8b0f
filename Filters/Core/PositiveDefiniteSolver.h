// PositiveDefiniteSolver: factor a sparse symmetric positive definite matrix once, solve many
// times.
//
// Uses CHOLMOD (through Eigen's CholmodSupport) when the project is built with SuiteSparse, and
// Eigen's SimplicialLDLT otherwise. The backend is hidden behind a PIMPL so that no caller includes
// CHOLMOD.
#ifndef tqm_PositiveDefiniteSolver_h
#define tqm_PositiveDefiniteSolver_h

#include "Status.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

namespace tqm
{

class PositiveDefiniteSolver
{
public:
  enum class Backend
  {
    Automatic, ///< CHOLMOD when available: simplicial below 50K unknowns, supernodal above
    CholmodSimplicial,
    CholmodSupernodal,
    EigenSimplicial, ///< Eigen's SimplicialLDLT, always available
  };

  explicit PositiveDefiniteSolver(Backend backend = Backend::Automatic);
  ~PositiveDefiniteSolver();
  PositiveDefiniteSolver(const PositiveDefiniteSolver&) = delete;
  PositiveDefiniteSolver& operator=(const PositiveDefiniteSolver&) = delete;

  /// True when the CHOLMOD backends were compiled in.
  static bool haveCholmod();

  /// Analyses and factors A (only its lower triangle is read). Fails when A is not positive
  /// definite.
  Status factor(const Eigen::SparseMatrix<double>& A);

  /// Solves A X = B for a block of right-hand sides; factor() must have succeeded. Reuses workspace
  /// from call to call, so one solver must not be used by two threads at once.
  /// @param[in] B  #A by k
  /// @param[out] X  #A by k (its storage is reused when it already has that size)
  Status solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const;

  /// Frees the buffers solve() keeps for the next call (sized for the widest block it solved):
  /// once a run of wide blocks is over, narrower solves need not hold that memory.
  void releaseWorkspace() const;

  /// The backend actually used (Automatic is resolved at factor()).
  Backend backend() const;

  /// How many right-hand sides solve() takes best at once with the backend actually used: 4 for
  /// the simplicial factors (their triangular solves step through right-hand sides four at a time,
  /// so wider blocks only grow the working set: armadillo's 80 harmonic functions 178 -> 124 ms
  /// from 16 to 4), 16 for the supernodal one (whose blocked solves gain with width: 288K vertices,
  /// 4.9 -> 4.2 s from 4 to 16).
  int preferredBlockSize() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

const char* toString(PositiveDefiniteSolver::Backend backend);

} // namespace tqm

#endif
