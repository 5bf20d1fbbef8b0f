#include "MeanValueParametrization.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCore>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#ifdef TQM_HAVE_KLU
#include <Eigen/KLUSupport>
#endif

#include <cmath>

namespace tqm
{

namespace
{
/// tan(theta / 2) of the angle between e1 and e2, as |e1 x e2| / (|e1||e2| + e1.e2): no
/// trigonometry, and positive for every angle below pi.
double halfAngleTangent(const Eigen::Vector3d& e1, const Eigen::Vector3d& e2)
{
  const double denominator = e1.norm() * e2.norm() + e1.dot(e2);
  const double numerator = e1.cross(e2).norm();
  // An angle of pi (a flat sliver) has an infinite tangent: a large, still finite, weight.
  return denominator > 1e-300 ? numerator / denominator : 1e12;
}
} // namespace

Status meanValueParametrization(const std::vector<Eigen::Vector3d>& V,
  const std::vector<std::array<int, 3>>& F,
  const std::vector<int>& boundary,
  const Eigen::MatrixX2d& boundaryUV,
  Eigen::MatrixX2d& UV,
  EdgeWeights weights)
{
  const int n = static_cast<int>(V.size());
  UV.setZero(n, 2);
  std::vector<int> unknown(n, 0); // index among the interior vertices, or -1 on the boundary
  for (size_t k = 0; k < boundary.size(); ++k)
  {
    unknown[boundary[k]] = -1;
    UV.row(boundary[k]) = boundaryUV.row(static_cast<Eigen::Index>(k));
  }
  int m = 0;
  for (int& u : unknown)
  {
    u = u < 0 ? -1 : m++;
  }
  if (m == 0)
  {
    return Status();
  }

  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(F.size() * (weights == EdgeWeights::MeanValue ? 9 : 18));
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(m, 2);
  // Row i of the system: w (u_i - u_j), u_j known or not.
  const auto addToRow = [&](int i, int j, double w)
  {
    if (unknown[i] < 0)
    {
      return;
    }
    entries.emplace_back(unknown[i], unknown[i], w);
    if (unknown[j] >= 0)
    {
      entries.emplace_back(unknown[i], unknown[j], -w);
    }
    else
    {
      rhs.row(unknown[i]) += w * UV.row(j);
    }
  };
  for (const auto& f : F)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int i = f[c];
      const Eigen::Vector3d e1 = V[f[(c + 1) % 3]] - V[i], e2 = V[f[(c + 2) % 3]] - V[i];
      const double t = halfAngleTangent(e1, e2);
      for (const auto& [j, length] :
        { std::pair<int, double>(f[(c + 1) % 3], e1.norm()), { f[(c + 2) % 3], e2.norm() } })
      {
        const double w = t / std::max(length, 1e-300);
        addToRow(i, j, w);
        if (weights == EdgeWeights::SymmetrizedMeanValue)
        {
          addToRow(j, i, w);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> A(m, m);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixX2d x;
  const char* singular = "the system is singular: a part of the disk does not reach its boundary";
  if (weights == EdgeWeights::SymmetrizedMeanValue)
  {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    if (ldlt.info() != Eigen::Success)
    {
      return Status::Error(singular);
    }
    x = ldlt.solve(rhs);
  }
  else
  {
    // These systems are small (a cell or a patch, tens to thousands of unknowns), where KLU's
    // left-looking LU costs a fraction of the supernodal SparseLU.
#ifdef TQM_HAVE_KLU
    Eigen::KLU<Eigen::SparseMatrix<double>> lu(A);
#else
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
#endif
    if (lu.info() != Eigen::Success)
    {
      return Status::Error(singular);
    }
    x = lu.solve(rhs);
  }
  for (int v = 0; v < n; ++v)
  {
    if (unknown[v] >= 0)
    {
      UV.row(v) = x.row(unknown[v]);
    }
  }
  return Status();
}

Eigen::MatrixX2d circleByArcLength(const std::vector<Eigen::Vector3d>& V,
  const std::vector<int>& loop)
{
  const int n = static_cast<int>(loop.size());
  std::vector<double> along(n + 1, 0.0);
  for (int k = 0; k < n; ++k)
  {
    along[k + 1] = along[k] + (V[loop[(k + 1) % n]] - V[loop[k]]).norm();
  }
  Eigen::MatrixX2d uv(n, 2);
  for (int k = 0; k < n; ++k)
  {
    const double angle = 2.0 * M_PI * along[k] / along[n];
    uv.row(k) << std::cos(angle), std::sin(angle);
  }
  return uv;
}

} // namespace tqm
