// QuadSurfaceDistance: distances from points to a quad mesh, each quad taken as the two triangles
// of its (0, 2) diagonal, as stage 4 and the quality statistics both measure them.
#ifndef tqm_QuadSurfaceDistance_h
#define tqm_QuadSurfaceDistance_h

#include "ParallelFor.h"
#include "Status.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace tqm
{

/// The quad mesh as a triangle surface, triangles 2q and 2q + 1 from quad q.
Status quadMeshTriangles(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  SurfaceMesh& triangles);

/// The closest point to p of a quad.
Eigen::Vector3d closestPointOnQuad(const Eigen::Vector3d& p,
  const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad);

/// The distance from p to a quad.
double distanceToQuad(const Eigen::Vector3d& p,
  const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad);

/// Every sample's nearest quad, and (if asked for) the distance to it; the samples are looked up
/// on `parallel` (the result does not depend on it). Fails, leaving -1 for every sample, when the
/// quads do not form a manifold surface.
Status nearestQuads(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<Eigen::Vector3d>& samples,
  std::vector<int>& quad,
  std::vector<double>* distance = nullptr,
  const ParallelExecutor& parallel = {});

} // namespace tqm

#endif
