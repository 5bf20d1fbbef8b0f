#include "QuadMeshStatistics.h"

#include "CornerAngle.h"
#include "QuadCorners.h"
#include "QuadSurfaceDistance.h"
#include "SurfaceProjector.h"

#include <algorithm>
#include <cmath>

namespace tqm
{

void quadMeshStatistics(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const SurfaceMesh& surface,
  const std::vector<int>& pointCurve,
  const std::vector<std::vector<Eigen::Vector3d>>& curves,
  QuadMeshStatistics& statistics,
  const ParallelExecutor& parallel)
{
  statistics = QuadMeshStatistics();
  if (quads.empty())
  {
    return;
  }
  constexpr double degrees = 180.0 / 3.14159265358979323846;
  std::vector<double> deviation;
  std::vector<int> valence(points.size(), 0);
  std::map<std::pair<int, int>, int> edgeUses;
  for (const auto& q : quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      const double angle =
        cornerAngle(points[q[c]], points[q[(c + 1) % 4]], points[q[(c + 3) % 4]]) * degrees;
      deviation.push_back(std::abs(90.0 - angle));
      ++edgeUses[std::minmax(q[c], q[(c + 1) % 4])];
    }
  }
  std::sort(deviation.begin(), deviation.end());
  double sum = 0.0;
  for (double d : deviation)
  {
    sum += d;
  }
  statistics.MeanCornerDeviation = sum / deviation.size();
  statistics.P95CornerDeviation =
    deviation[std::min(deviation.size() - 1, static_cast<size_t>(0.95 * deviation.size()))];
  statistics.MaxCornerDeviation = deviation.back();
  statistics.Bend.resize(quads.size());
  for (size_t q = 0; q < quads.size(); ++q)
  {
    const double bend = quadBend(points, quads[q]);
    statistics.Bend[q] = bend;
    statistics.MaxBend = std::max(statistics.MaxBend, bend);
    statistics.FoldedOverQuads += bend > FoldedOverBend;
  }

  // Valence: edges at a point.
  std::vector<char> onBoundary(points.size(), 0);
  for (const auto& [edge, uses] : edgeUses)
  {
    ++valence[edge.first];
    ++valence[edge.second];
    if (uses == 1)
    {
      onBoundary[edge.first] = onBoundary[edge.second] = 1;
    }
  }
  for (size_t v = 0; v < points.size(); ++v)
  {
    if (valence[v] == 0)
    {
      continue;
    }
    ++statistics.ValenceHistogram[valence[v]];
    if (onBoundary[v])
    {
      statistics.IrregularBoundaryVertices += valence[v] != 3;
    }
    else
    {
      statistics.ExtraordinaryVertices += valence[v] != 4;
    }
  }

  statistics.Valence = valence;
  if (surface.faceCount() == 0)
  {
    return; // nothing to measure distances against
  }
  // Hausdorff, both ways: quad points to the surface, surface vertices to the quads' triangles
  // (each distance on its own, the largest taken after: the same on any executor).
  const SurfaceProjector toSurface(surface);
  std::vector<double> away(points.size(), 0.0);
  constexpr int grain = 4096;
  parallelFor(parallel,
    static_cast<int>(points.size()),
    grain,
    [&](int begin, int end)
    {
      int face;
      Eigen::Vector3d normal;
      for (int v = begin; v < end; ++v)
      {
        if (valence[v] > 0)
        {
          away[v] = (toSurface.closestPoint(points[v], face, normal) - points[v]).norm();
        }
      }
    });
  double hausdorff = 0.0;
  for (double d : away)
  {
    hausdorff = std::max(hausdorff, d);
  }
  std::vector<int> nearest;
  std::vector<double> distance;
  nearestQuads(points,
    quads,
    surface.vertexPositions(),
    nearest,
    &distance,
    parallel); // none if the quads are no surface
  for (double d : distance)
  {
    hausdorff = std::max(hausdorff, d);
  }
  statistics.HausdorffDistance = hausdorff;

  for (size_t v = 0; v < points.size(); ++v)
  {
    const int c = v < pointCurve.size() ? pointCurve[v] : -1;
    if (c < 0 || c >= static_cast<int>(curves.size()) || curves[c].size() < 2)
    {
      continue;
    }
    const double nearest = (tqm::closestPointOnPolyline(curves[c], points[v]) - points[v]).norm();
    statistics.FeatureAlignmentError = std::max(statistics.FeatureAlignmentError, nearest);
  }
}

} // namespace tqm
