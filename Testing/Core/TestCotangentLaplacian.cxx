#include "CotangentLaplacian.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

using namespace tqm;

namespace
{
Eigen::MatrixXd laplacianOf(const test::MeshData& data, bool clamp = true)
{
  const SurfaceMesh mesh = test::buildMesh(data);
  Eigen::SparseMatrix<double> L;
  CotangentLaplacianReport report;
  CotangentLaplacianOptions options;
  options.ClampNegativeWeights = clamp;
  cotangentLaplacian(mesh, options, L, report);
  EXPECT_TRUE(report.DegenerateFaces.empty());
  return Eigen::MatrixXd(L);
}
} // namespace

TEST(CotangentLaplacian, IsSymmetricWithZeroRowSums)
{
  const Eigen::MatrixXd L = laplacianOf(test::icosphere(2));
  EXPECT_LT((L - L.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(L.rowwise().sum().cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(L.diagonal().minCoeff(), 0.0);
}

TEST(CotangentLaplacian, ReproducesLinearFunctionsOnAFlatGrid)
{
  const int n = 8;
  const test::MeshData grid = test::grid(n);
  const Eigen::MatrixXd L = laplacianOf(grid);
  const Eigen::VectorXd u =
    0.3 * grid.V.col(0) - 1.7 * grid.V.col(1) + Eigen::VectorXd::Constant(grid.V.rows(), 2.0);
  const Eigen::VectorXd Lu = L * u;
  for (int j = 1; j < n; ++j)
  {
    for (int i = 1; i < n; ++i)
    {
      EXPECT_NEAR(Lu(i + (n + 1) * j), 0.0, 1e-12) << "interior vertex (" << i << ", " << j << ")";
    }
  }
  // And a non-trivial value on the boundary, so the check above is not vacuous.
  EXPECT_GT(Lu.cwiseAbs().maxCoeff(), 0.1);
}

TEST(CotangentLaplacian, ClampingRemovesNegativeWeights)
{
  // A strip whose middle edge is opposite two obtuse angles: its cotangent weight is negative.
  test::MeshData kite;
  kite.V.resize(4, 3);
  kite.V << 0, 0, 0, 4, 0, 0, 2, 0.3, 0, 2, -0.3, 0;
  kite.F.resize(2, 3);
  kite.F << 0, 3, 1, 0, 1, 2; // edge (0, 1) is opposite the obtuse angles at 2 and 3
  const Eigen::MatrixXd raw = laplacianOf(kite, false);
  const Eigen::MatrixXd clamped = laplacianOf(kite, true);
  EXPECT_GT(raw(0, 1), 0.0); // L(i,j) = -w_ij > 0 means a negative weight
  EXPECT_EQ(clamped(0, 1), 0.0);
  EXPECT_LT(clamped.rowwise().sum().cwiseAbs().maxCoeff(), 1e-12);
}

TEST(CotangentLaplacian, SkipsZeroAreaFacesButKeepsTheMeshConnected)
{
  test::MeshData sliver = test::grid(2);
  // The centre vertex moved onto edge (0, 1): face (0, 1, 4) loses its area.
  sliver.V.row(4) << 0.5, 0.0, 0.0;
  const SurfaceMesh mesh = test::buildMesh(sliver);
  Eigen::SparseMatrix<double> L;
  CotangentLaplacianReport report;
  cotangentLaplacian(mesh, CotangentLaplacianOptions(), L, report);
  EXPECT_FALSE(report.DegenerateFaces.empty());
  EXPECT_TRUE(Eigen::MatrixXd(L).allFinite());
}
