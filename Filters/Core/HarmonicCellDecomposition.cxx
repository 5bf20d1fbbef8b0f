#include "HarmonicCellDecomposition.h"

#include "HarmonicSolver.h"

#include <algorithm>
#include <chrono>

namespace tqm
{

namespace
{
constexpr double kTieTolerance = 1e-10;

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

Status harmonicCellDecomposition(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const HarmonicCellDecompositionOptions& options,
  HarmonicCellDecompositionResult& result,
  const ProgressCallback& progress)
{
  const int nv = mesh.vertexCount();
  const int nf = features.size();
  if (nf == 0)
  {
    return Status::Error("no features");
  }
  result = HarmonicCellDecompositionResult();

  auto start = std::chrono::steady_clock::now();
  Eigen::SparseMatrix<double> L;
  CotangentLaplacianReport report;
  cotangentLaplacian(mesh, options.Laplacian, L, report);
  result.DegenerateFaces = std::move(report.DegenerateFaces);
  result.LaplacianSeconds = secondsSince(start);

  HarmonicSolver solver(options.Backend);
  if (Status st = solver.precompute(L, features); !st)
  {
    return st;
  }
  result.Backend = solver.backend();
  result.FactorSeconds = solver.factorSeconds();
  if (progress && !progress(0.1))
  {
    return Status::Error("aborted");
  }

  start = std::chrono::steady_clock::now();
  result.Label.assign(nv, -1);
  result.Max.assign(nv, -1.0);
  std::vector<double> labelValue(nv, -1.0);
  if (options.KeepFields)
  {
    result.Fields.resize(nv, nf);
  }
  const int block = std::max(1, options.BlockSize);
  Eigen::MatrixXd H;
  for (int first = 0; first < nf; first += block)
  {
    const int count = std::min(block, nf - first);
    if (Status st = solver.solve(first, count, H); !st)
    {
      return st;
    }
    for (int k = 0; k < count; ++k)
    {
      for (int v = 0; v < nv; ++v)
      {
        // Values closer than the tolerance are a tie, which the smaller index keeps; so labels do
        // not depend on the solver's rounding where a symmetric model makes two functions equal.
        if (H(v, k) > labelValue[v] + kTieTolerance)
        {
          labelValue[v] = H(v, k);
          result.Label[v] = first + k;
        }
        result.Max[v] = std::max(result.Max[v], H(v, k));
      }
    }
    if (options.KeepFields)
    {
      result.Fields.middleCols(first, count) = H;
    }
    if (progress && !progress(0.1 + 0.9 * (first + count) / nf))
    {
      return Status::Error("aborted");
    }
  }
  // A feature vertex keeps its feature, whatever roundoff says about neighbouring functions.
  for (int v = 0; v < nv; ++v)
  {
    if (features.VertexFeature[v] >= 0)
    {
      result.Label[v] = features.VertexFeature[v];
    }
  }
  result.SolveSeconds = secondsSince(start);
  return Status();
}

} // namespace tqm
