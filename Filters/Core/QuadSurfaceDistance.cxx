#include "QuadSurfaceDistance.h"

#include "SurfaceProjector.h"

namespace tqm
{

Status quadMeshTriangles(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  SurfaceMesh& triangles)
{
  Eigen::MatrixX3d V(points.size(), 3);
  for (size_t v = 0; v < points.size(); ++v)
  {
    V.row(v) = points[v].transpose();
  }
  Eigen::MatrixX3i F(2 * quads.size(), 3);
  for (size_t q = 0; q < quads.size(); ++q)
  {
    F.row(2 * q) << quads[q][0], quads[q][1], quads[q][2];
    F.row(2 * q + 1) << quads[q][0], quads[q][2], quads[q][3];
  }
  return SurfaceMesh::build(V, F, triangles);
}

Eigen::Vector3d closestPointOnQuad(const Eigen::Vector3d& p,
  const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad)
{
  const Eigen::Vector3d& a = points[quad[0]];
  const Eigen::Vector3d& c = points[quad[2]];
  const Eigen::Vector3d first = closestPointOnTriangle(p, a, points[quad[1]], c);
  const Eigen::Vector3d second = closestPointOnTriangle(p, a, c, points[quad[3]]);
  return (first - p).squaredNorm() <= (second - p).squaredNorm() ? first : second;
}

double distanceToQuad(const Eigen::Vector3d& p,
  const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad)
{
  return (closestPointOnQuad(p, points, quad) - p).norm();
}

Status nearestQuads(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<Eigen::Vector3d>& samples,
  std::vector<int>& quad,
  std::vector<double>* distance,
  const ParallelExecutor& parallel)
{
  quad.assign(samples.size(), -1);
  if (distance)
  {
    distance->assign(samples.size(), 0.0);
  }
  SurfaceMesh triangles;
  if (const Status st = quadMeshTriangles(points, quads, triangles); !st)
  {
    return st;
  }
  const SurfaceProjector projector(triangles);
  const std::vector<int> order = projector.queryOrder(samples);
  constexpr int grain = 4096;
  parallelFor(parallel,
    static_cast<int>(samples.size()),
    grain,
    [&](int begin, int end)
    {
      Eigen::Vector3d normal;
      for (int i = begin; i < end; ++i)
      {
        const int s = order[i];
        int face = -1;
        const Eigen::Vector3d closest = projector.closestPoint(samples[s], face, normal);
        quad[s] = face / 2;
        if (distance)
        {
          (*distance)[s] = (closest - samples[s]).norm();
        }
      }
    });
  return Status();
}

} // namespace tqm
