#include "HarmonicCellDecomposition.h"

#include "HarmonicArgmax.h"
#include "Stopwatch.h"

#include <algorithm>

namespace tqm
{

Status harmonicCellDecomposition(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const HarmonicCellDecompositionOptions& options,
  HarmonicCellDecompositionResult& result,
  const ProgressCallback& progress)
{
  HarmonicSolver solver(options.Backend);
  return harmonicCellDecomposition(mesh, features, options, solver, nullptr, result, progress);
}

Status harmonicCellDecomposition(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const HarmonicCellDecompositionOptions& options,
  HarmonicSolver& solver,
  Eigen::MatrixXd* freeFields,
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

  Stopwatch clock;
  Eigen::SparseMatrix<double> L;
  CotangentLaplacianReport report;
  cotangentLaplacian(mesh, options.Laplacian, L, report);
  result.DegenerateFaces = std::move(report.DegenerateFaces);
  result.LaplacianSeconds = clock.lap();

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

  clock.lap();
  if (options.KeepFields)
  {
    result.Fields.resize(nv, nf);
  }
  if (freeFields)
  {
    freeFields->resize(solver.freeVertexCount(), nf);
  }
  std::vector<int> vertices(nv);
  for (int v = 0; v < nv; ++v)
  {
    vertices[v] = v;
  }
  HarmonicArgmax argmax(nv, vertices);
  const int block = options.BlockSize > 0 ? options.BlockSize : solver.preferredBlockSize();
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
      argmax.add(first + k, H.col(k).data());
    }
    if (options.KeepFields)
    {
      result.Fields.middleCols(first, count) = H;
    }
    if (freeFields)
    {
      for (int i = 0; i < solver.freeVertexCount(); ++i)
      {
        freeFields->row(i).segment(first, count) = H.row(solver.freeVertices()[i]);
      }
    }
    if (progress && !progress(0.1 + 0.9 * (first + count) / nf))
    {
      return Status::Error("aborted");
    }
  }
  // The blocks' buffers (several times #V by the block's width) are not kept for the narrower
  // solves that may follow (IncrementalHarmonicDecomposition's): at 288K vertices 75 MB less at
  // stage 2's peak, which comes later, in the patch layout.
  solver.releaseWorkspace();
  argmax.finish(features, result.Label, result.Max);
  result.SolveSeconds = clock.lap();
  return Status();
}

} // namespace tqm
