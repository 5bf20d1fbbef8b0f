#include "DecompositionTopology.h"
#include "HarmonicCellDecomposition.h"
#include "HarmonicSolver.h"
#include "IncrementalHarmonicDecomposition.h"
#include "PositiveDefiniteSolver.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

using namespace tqm;

namespace
{
FeatureSet resolve(const SurfaceMesh& mesh, const FeatureInput& input)
{
  FeatureSet features;
  const Status st = buildFeatureSet(mesh, input, features);
  EXPECT_TRUE(st.ok()) << st.message();
  return features;
}

HarmonicCellDecompositionResult decompose(const SurfaceMesh& mesh,
  const FeatureSet& features,
  HarmonicCellDecompositionOptions options = HarmonicCellDecompositionOptions())
{
  options.KeepFields = true;
  HarmonicCellDecompositionResult result;
  const Status st = harmonicCellDecomposition(mesh, features, options, result);
  EXPECT_TRUE(st.ok()) << st.message();
  return result;
}

/// Updates `incremental` to `input` (its first features with `added` sites) and checks the labels
/// and maxima against decomposing `input` afresh; returns the labels.
std::vector<int> expectUpdateIsFresh(IncrementalHarmonicDecomposition& incremental,
  const SurfaceMesh& mesh,
  const FeatureInput& input,
  const std::vector<int>& added,
  const std::string& what)
{
  const FeatureSet features = resolve(mesh, input);
  HarmonicCellDecompositionResult updated;
  const Status st = incremental.update(features, added, updated);
  EXPECT_TRUE(st.ok()) << what << ": " << st.message();
  const HarmonicCellDecompositionResult fresh = decompose(mesh, features);
  EXPECT_EQ(updated.Label, fresh.Label) << what;
  for (int v = 0; v < mesh.vertexCount() && st.ok(); ++v)
  {
    EXPECT_NEAR(updated.Max[v], fresh.Max[v], 1e-9) << what << ", vertex " << v;
    if (std::abs(updated.Max[v] - fresh.Max[v]) > 1e-9)
    {
      break; // one vertex tells
    }
  }
  return updated.Label;
}
} // namespace

TEST(HarmonicCellDecomposition, OctahedralSitesGiveSixDiskCellsAndEightJunctions)
{
  const test::MeshData sphere = test::icosphere(4);
  const SurfaceMesh mesh = test::buildMesh(sphere);
  const FeatureSet features = resolve(mesh, test::octahedralSites(sphere.V));
  const HarmonicCellDecompositionResult result = decompose(mesh, features);

  DecompositionTopology topology;
  decompositionTopology(mesh, result.Label, features.size(), topology);
  ASSERT_EQ(topology.Cells.size(), 6u);
  for (size_t c = 0; c < 6; ++c)
  {
    EXPECT_TRUE(topology.Cells[c].isDisk()) << "cell " << c;
    EXPECT_EQ(topology.Cells[c].ComponentCount, 1) << "cell " << c;
  }
  ASSERT_EQ(topology.Junctions.size(), 8u);
  std::set<std::vector<int>> triples;
  for (const Junction& j : topology.Junctions)
  {
    ASSERT_EQ(j.Labels.size(), 3u);
    triples.insert(j.Labels);
  }
  // One junction per octant: one site of each axis pair (+x/-x are sites 0/1, and so on).
  EXPECT_EQ(triples.size(), 8u);
  for (const auto& t : triples)
  {
    EXPECT_EQ(t[0] / 2, 0);
    EXPECT_EQ(t[1] / 2, 1);
    EXPECT_EQ(t[2] / 2, 2);
  }
  // Each cell meets the four cells of the other axes once, and never its opposite.
  EXPECT_EQ(topology.Interfaces.size(), 12u);
  EXPECT_TRUE(topology.closedBallProperty());
}

TEST(HarmonicCellDecomposition, FieldsSumToOneAndObeyTheMaximumPrinciple)
{
  const test::MeshData sphere = test::icosphere(3);
  const SurfaceMesh mesh = test::buildMesh(sphere);
  FeatureInput input = test::octahedralSites(sphere.V);
  // A curve of two segments sharing an endpoint, so shared-endpoint values are exercised too.
  const int a = test::nearestVertex(sphere.V, Eigen::RowVector3d(0.6, 0.6, 0.52).normalized());
  const int b = test::nearestVertex(sphere.V, Eigen::RowVector3d(0.7, 0.3, 0.65).normalized());
  const int c = test::nearestVertex(sphere.V, Eigen::RowVector3d(0.3, 0.7, 0.65).normalized());
  input.Curves = { { a, b }, { a, c } };
  const FeatureSet features = resolve(mesh, input);
  const HarmonicCellDecompositionResult result = decompose(mesh, features);

  ASSERT_EQ(result.Fields.cols(), features.size());
  const Eigen::VectorXd sums = result.Fields.rowwise().sum();
  EXPECT_LT((sums.array() - 1.0).abs().maxCoeff(), 1e-10);
  EXPECT_GE(result.Fields.minCoeff(), -1e-12);
  EXPECT_LE(result.Fields.maxCoeff(), 1.0 + 1e-12);
  // Strict maximum principle: a free vertex is never above all its neighbours (nor below all of
  // them).
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    if (features.VertexFeature[v] >= 0)
    {
      continue;
    }
    for (int k = 0; k < features.size(); ++k)
    {
      double lo = 2.0, hi = -1.0;
      for (const int* n = mesh.neighborsBegin(v); n != mesh.neighborsEnd(v); ++n)
      {
        lo = std::min(lo, result.Fields(*n, k));
        hi = std::max(hi, result.Fields(*n, k));
      }
      EXPECT_GE(result.Fields(v, k), lo - 1e-12);
      EXPECT_LE(result.Fields(v, k), hi + 1e-12);
    }
  }
  // Labels are the argmax and constrained vertices keep their feature.
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    Eigen::Index best;
    const double max = result.Fields.row(v).maxCoeff(&best);
    EXPECT_DOUBLE_EQ(result.Max[v], max);
    if (features.VertexFeature[v] >= 0)
    {
      EXPECT_EQ(result.Label[v], features.VertexFeature[v]);
    }
    else
    {
      EXPECT_EQ(result.Label[v], best);
    }
  }
}

TEST(HarmonicCellDecomposition, BlockSizeAndBackendDoNotChangeTheLabels)
{
  const test::MeshData sphere = test::icosphere(3);
  const SurfaceMesh mesh = test::buildMesh(sphere);
  FeatureInput input;
  for (int k = 0; k < 40; ++k)
  {
    input.Sites.push_back((k * 97) % mesh.vertexCount());
  }
  const FeatureSet features = resolve(mesh, input);
  HarmonicCellDecompositionOptions options;
  options.BlockSize = 40;
  const auto reference = decompose(mesh, features, options);
  options.BlockSize = 3;
  options.Backend = PositiveDefiniteSolver::Backend::EigenSimplicial;
  const auto other = decompose(mesh, features, options);
  EXPECT_LT((reference.Fields - other.Fields).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(reference.Label, other.Label);
  if (PositiveDefiniteSolver::haveCholmod())
  {
    EXPECT_NE(reference.Backend, PositiveDefiniteSolver::Backend::EigenSimplicial);
  }
}

TEST(HarmonicSolver, SolvesALinearProblemOnAGridExactly)
{
  // Two opposite sides of a grid as the only features: with natural boundary conditions on the
  // other two sides, the harmonic functions are the linear ramps between them.
  const int n = 6;
  const test::MeshData grid = test::grid(n);
  const SurfaceMesh mesh = test::buildMesh(grid);
  FeatureSet features;
  features.VertexFeature.assign(mesh.vertexCount(), -1);
  for (int side = 0; side < 2; ++side)
  {
    Feature f;
    f.Kind = FeatureKind::Curve;
    for (int j = 0; j <= n; ++j)
    {
      const int v = (side == 0 ? 0 : n) + (n + 1) * j;
      f.Vertices.push_back(v);
      features.VertexFeature[v] = side;
    }
    features.Features.push_back(f);
  }
  Eigen::SparseMatrix<double> L;
  CotangentLaplacianReport report;
  cotangentLaplacian(mesh, CotangentLaplacianOptions(), L, report);
  HarmonicSolver solver;
  ASSERT_TRUE(solver.precompute(L, features).ok());
  Eigen::MatrixXd H;
  ASSERT_TRUE(solver.solve(0, 2, H).ok());
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    const double x = grid.V(v, 0) / n;
    EXPECT_NEAR(H(v, 0), 1.0 - x, 1e-12);
    EXPECT_NEAR(H(v, 1), x, 1e-12);
  }
}

namespace
{
/// The 5-point Laplacian of an m x m grid plus `shift` times the identity: positive definite.
/// With `diagonals`, every point is joined to its diagonal neighbours too (another pattern, so
/// another fill-reducing permutation).
Eigen::SparseMatrix<double> gridMatrix(int m, double shift, bool diagonals = false)
{
  std::vector<Eigen::Triplet<double>> entries;
  const auto at = [m](int i, int j) { return i + m * j; };
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < m; ++i)
    {
      double degree = 0.0;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          const bool edge = (di == 0) != (dj == 0);
          const bool diagonal = di != 0 && dj != 0;
          if (!(edge || (diagonals && diagonal)) || i + di < 0 || i + di >= m || j + dj < 0 ||
            j + dj >= m)
          {
            continue;
          }
          entries.emplace_back(at(i, j), at(i + di, j + dj), -1.0);
          degree += 1.0;
        }
      }
      entries.emplace_back(at(i, j), at(i, j), degree + shift);
    }
  }
  Eigen::SparseMatrix<double> A(m * m, m * m);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}
} // namespace

TEST(PositiveDefiniteSolver, SparseRightHandSidesSolveAsDenseOnes)
{
  // CHOLMOD's simplicial factor solves a column with few nonzeros forward on its reach only:
  // unit columns, a few nonzeros, an empty column and a dense one all agree with Eigen's solver
  // and leave residuals at rounding, and again after factoring a matrix of another pattern.
  if (!PositiveDefiniteSolver::haveCholmod())
  {
    GTEST_SKIP() << "built without CHOLMOD";
  }
  for (const bool diagonals : { false, true })
  {
    const Eigen::SparseMatrix<double> A = gridMatrix(30, 0.01, diagonals);
    const Eigen::Index n = A.rows();
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 6);
    B(0, 0) = 1.0;
    B(n / 2, 1) = 1.0;
    B(17, 2) = 0.5;
    B(400, 2) = -2.0;
    B(899, 2) = 1.5;
    B.col(4) = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
    B(123, 5) = 3.0;
    PositiveDefiniteSolver cholmod(PositiveDefiniteSolver::Backend::CholmodSimplicial);
    PositiveDefiniteSolver eigen(PositiveDefiniteSolver::Backend::EigenSimplicial);
    // First another matrix, solved, then refactored: the permutation is the new factor's.
    const Eigen::SparseMatrix<double> other = gridMatrix(30, 0.5, !diagonals);
    Eigen::MatrixXd X, Y;
    ASSERT_TRUE(cholmod.factor(other).ok());
    ASSERT_TRUE(cholmod.solve(B, X).ok());
    EXPECT_LT((other * X - B).cwiseAbs().maxCoeff(), 1e-12 * X.cwiseAbs().maxCoeff());
    ASSERT_TRUE(cholmod.factor(A).ok());
    ASSERT_TRUE(eigen.factor(A).ok());
    ASSERT_TRUE(cholmod.solve(B, X).ok());
    ASSERT_TRUE(eigen.solve(B, Y).ok());
    ASSERT_EQ(X.rows(), n);
    ASSERT_EQ(X.cols(), B.cols());
    for (Eigen::Index k = 0; k < B.cols(); ++k)
    {
      const double scale = std::max(1.0, Y.col(k).cwiseAbs().maxCoeff());
      EXPECT_LT((X.col(k) - Y.col(k)).cwiseAbs().maxCoeff(), 1e-12 * scale) << "column " << k;
      EXPECT_LT((A * X.col(k) - B.col(k)).cwiseAbs().maxCoeff(), 1e-12 * scale) << "column " << k;
    }
    EXPECT_EQ(X.col(3).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(IncrementalHarmonicDecomposition, AddedSitesGiveTheFreshDecompositionRoundAfterRound)
{
  // A curve (so that feature indices shift when sites are added) and the octahedral sites; then
  // two rounds of several sites and ten of one, as stage 2 adds them, each correcting the last
  // round's functions: every update must equal decomposing the larger set afresh (rounding must
  // not build up), and a refused update leaves the object as it was.
  const SurfaceMesh mesh = test::buildMesh(test::icosphere(3));
  FeatureInput input = test::octahedralSites(mesh.positions());
  input.Curves.push_back({ test::nearestVertex(mesh.positions(), Eigen::RowVector3d(0.6, 0.6, 0.5)),
    test::nearestVertex(mesh.positions(), Eigen::RowVector3d(0.5, 0.6, -0.6)) });
  IncrementalHarmonicDecomposition incremental;
  HarmonicCellDecompositionResult first;
  ASSERT_TRUE(
    incremental.initialize(mesh, resolve(mesh, input), HarmonicCellDecompositionOptions(), first)
      .ok());
  // No site added yet: the first decomposition again (a relabelling without corrections).
  EXPECT_EQ(expectUpdateIsFresh(incremental, mesh, input, {}, "no sites"), first.Label);
  std::vector<std::vector<Eigen::RowVector3d>> rounds{
    { { -0.6, 0.6, 0.5 }, { 0.6, -0.6, -0.5 } },
    { { -0.5, -0.6, 0.6 }, { 0.2, 0.9, 0.3 }, { -0.7, 0.1, -0.7 } },
  };
  for (int k = 0; k < 10; ++k)
  {
    const double angle = 0.9 + k * 2.4; // a golden-angle spiral, off the other sites
    rounds.push_back(
      { { std::cos(angle) * 0.6, std::sin(angle) * 0.6, (k % 2 ? 0.5 : -0.5) + 0.02 * k } });
  }
  std::vector<int> added;
  for (size_t r = 0; r < rounds.size(); ++r)
  {
    FeatureInput next = input;
    std::vector<int> sites = added;
    for (const auto& p : rounds[r])
    {
      sites.push_back(test::nearestVertex(mesh.positions(), p.normalized()));
      next.Sites.push_back(sites.back());
    }
    if (r == 6)
    {
      // Features with the new sites but a site list without them: refused.
      HarmonicCellDecompositionResult refused;
      EXPECT_FALSE(incremental.update(resolve(mesh, next), added, refused).ok());
    }
    input = next;
    added = sites;
    // The added sites have cells of their own.
    EXPECT_NE(expectUpdateIsFresh(incremental, mesh, input, added, "round " + std::to_string(r)),
      first.Label);
    if (r == 3)
    {
      // The same sites again: nothing to correct, the same decomposition.
      expectUpdateIsFresh(incremental, mesh, input, added, "round 3 again");
    }
  }
  // Features that are not the first ones plus sites are refused.
  FeatureInput other = input;
  other.Curves.clear();
  HarmonicCellDecompositionResult refused;
  EXPECT_FALSE(incremental.update(resolve(mesh, other), added, refused).ok());
}

TEST(PositiveDefiniteSolver, SolvesTheSameAfterReleasingItsWorkspace)
{
  // The buffers a wide block left are freed; the next solves, narrower and then wide again,
  // allocate afresh and give the same bits (the simplicial factor's sparse forward pass keeps
  // the most: its permutation's inverse and the pattern's buffers).
  const Eigen::SparseMatrix<double> A = gridMatrix(20, 0.1, true);
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 8);
  for (Eigen::Index k = 0; k < B.cols(); ++k)
  {
    B(37 * k % n, k) = 1.0 + k;
  }
  B.col(7) = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  for (const auto backend : { PositiveDefiniteSolver::Backend::CholmodSimplicial,
         PositiveDefiniteSolver::Backend::CholmodSupernodal,
         PositiveDefiniteSolver::Backend::EigenSimplicial })
  {
    PositiveDefiniteSolver solver(backend);
    ASSERT_TRUE(solver.factor(A).ok()) << toString(backend);
    Eigen::MatrixXd wide, narrow, again, narrowAfter, wideAfter;
    ASSERT_TRUE(solver.solve(B, wide).ok());
    ASSERT_TRUE(solver.solve(B.leftCols(3), narrow).ok());
    solver.releaseWorkspace();
    ASSERT_TRUE(solver.solve(B.leftCols(3), narrowAfter).ok());
    ASSERT_TRUE(solver.solve(B, wideAfter).ok());
    solver.releaseWorkspace();
    solver.releaseWorkspace(); // twice is harmless
    ASSERT_TRUE(solver.solve(B, again).ok());
    EXPECT_EQ(narrowAfter, narrow) << toString(backend);
    EXPECT_EQ(wideAfter, wide) << toString(backend);
    EXPECT_EQ(again, wide) << toString(backend);
    EXPECT_LT((A * wide - B).cwiseAbs().maxCoeff(), 1e-12 * wide.cwiseAbs().maxCoeff());
  }
}
