#include "SurfaceProjector.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tqm
{

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p,
  const Eigen::Vector3d& a,
  const Eigen::Vector3d& b,
  const Eigen::Vector3d& c)
{
  // By the Voronoi regions of the triangle's vertices, edges and face.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return a;
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0.0))
  {
    return a; // a degenerate triangle
  }
  return a + ab * (vb / denominator) + ac * (vc / denominator);
}

Eigen::Vector3d closestPointOnPolyline(const std::vector<Eigen::Vector3d>& line,
  const Eigen::Vector3d& p)
{
  Eigen::Vector3d best = line.front();
  double bestDistance = (p - best).squaredNorm();
  for (size_t k = 0; k + 1 < line.size(); ++k)
  {
    const Eigen::Vector3d d = line[k + 1] - line[k];
    const double len2 = d.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - line[k]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d q = line[k] + s * d;
    if ((p - q).squaredNorm() < bestDistance)
    {
      bestDistance = (p - q).squaredNorm();
      best = q;
    }
  }
  return best;
}

SurfaceProjector::SurfaceProjector(const SurfaceMesh& mesh)
  : Mesh(mesh)
{
  const Eigen::MatrixX3d& V = mesh.positions();
  const Eigen::MatrixX3i& F = mesh.faces();
  this->Origin = V.colwise().minCoeff().transpose();
  const Eigen::Vector3d extent = V.colwise().maxCoeff().transpose() - this->Origin;
  // About one face per cell.
  const double volume = std::max(extent.prod(), 1e-300);
  this->CellSize =
    std::max(std::cbrt(volume / std::max(1, mesh.faceCount())), 1e-12 * extent.maxCoeff());
  for (int k = 0; k < 3; ++k)
  {
    this->Resolution[k] = std::clamp(static_cast<int>(extent(k) / this->CellSize) + 1, 1, 1024);
  }
  const auto cellOf = [this](const Eigen::Vector3d& x, int k)
  {
    return std::clamp(
      static_cast<int>((x(k) - this->Origin(k)) / this->CellSize), 0, this->Resolution[k] - 1);
  };
  const int cells = this->Resolution[0] * this->Resolution[1] * this->Resolution[2];
  std::vector<std::vector<int>> bins(cells);
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    Eigen::Vector3d lo = V.row(F(f, 0)), hi = lo;
    for (int c = 1; c < 3; ++c)
    {
      lo = lo.cwiseMin(V.row(F(f, c)).transpose());
      hi = hi.cwiseMax(V.row(F(f, c)).transpose());
    }
    for (int z = cellOf(lo, 2); z <= cellOf(hi, 2); ++z)
    {
      for (int y = cellOf(lo, 1); y <= cellOf(hi, 1); ++y)
      {
        for (int x = cellOf(lo, 0); x <= cellOf(hi, 0); ++x)
        {
          bins[x + this->Resolution[0] * (y + this->Resolution[1] * z)].push_back(f);
        }
      }
    }
  }
  this->CellStart.assign(cells + 1, 0);
  for (int c = 0; c < cells; ++c)
  {
    this->CellStart[c + 1] = this->CellStart[c] + static_cast<int>(bins[c].size());
    this->CellFaces.insert(this->CellFaces.end(), bins[c].begin(), bins[c].end());
  }
}

Eigen::Vector3d SurfaceProjector::closestPoint(const Eigen::Vector3d& p,
  int& face,
  Eigen::Vector3d& normal) const
{
  const Eigen::MatrixX3d& V = this->Mesh.positions();
  const Eigen::MatrixX3i& F = this->Mesh.faces();
  int centre[3];
  for (int k = 0; k < 3; ++k)
  {
    centre[k] = std::clamp(static_cast<int>(std::floor((p(k) - this->Origin(k)) / this->CellSize)),
      0,
      this->Resolution[k] - 1);
  }
  // How far p lies outside the grid: shells nearer than that hold nothing closer.
  double outside = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double lo = this->Origin(k), hi = lo + this->Resolution[k] * this->CellSize;
    outside = std::max({ outside, lo - p(k), p(k) - hi });
  }
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d closest = p;
  face = -1;
  const int maxRing = std::max({ this->Resolution[0], this->Resolution[1], this->Resolution[2] });
  for (int ring = 0; ring <= maxRing; ++ring)
  {
    // Every point outside the shells searched so far is at least this far from p.
    const double reach = std::max(0.0, (ring - 1) * this->CellSize) + std::max(0.0, outside);
    if (face >= 0 && reach * reach > best)
    {
      break;
    }
    for (int z = centre[2] - ring; z <= centre[2] + ring; ++z)
    {
      for (int y = centre[1] - ring; y <= centre[1] + ring; ++y)
      {
        for (int x = centre[0] - ring; x <= centre[0] + ring; ++x)
        {
          const bool onShell =
            std::max(
              { std::abs(x - centre[0]), std::abs(y - centre[1]), std::abs(z - centre[2]) }) ==
            ring;
          if (!onShell || x < 0 || y < 0 || z < 0 || x >= this->Resolution[0] ||
            y >= this->Resolution[1] || z >= this->Resolution[2])
          {
            continue;
          }
          const int cell = x + this->Resolution[0] * (y + this->Resolution[1] * z);
          for (int i = this->CellStart[cell]; i < this->CellStart[cell + 1]; ++i)
          {
            const int f = this->CellFaces[i];
            const Eigen::Vector3d q =
              closestPointOnTriangle(p, V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2)));
            const double d = (q - p).squaredNorm();
            if (d < best || (d == best && f < face))
            {
              best = d;
              closest = q;
              face = f;
            }
          }
        }
      }
    }
  }
  const Eigen::Vector3d a = V.row(F(face, 0)), b = V.row(F(face, 1)), c = V.row(F(face, 2));
  normal = (b - a).cross(c - a).normalized();
  return closest;
}

} // namespace tqm
