// SurfaceProjector: the closest point of a triangle surface to a query point, with the surface's
// normal there.
//
// Triangles are binned in a uniform grid of cells about 1.5 mean edge lengths wide, only the
// occupied cells stored (sorted keys); a query visits shells of cells around the query's cell,
// nearest first, and stops once no farther shell can hold a closer point (past 8 shells it tests
// every triangle). Stage 4 projects every point after every move, so this is its inner loop (a
// vtkStaticCellLocator query, which builds a generic cell per candidate, was 60 % of the time).
#ifndef tqm_SurfaceProjector_h
#define tqm_SurfaceProjector_h

#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace tqm
{

class SurfaceProjector
{
public:
  explicit SurfaceProjector(const SurfaceMesh& mesh);

  /// The closest point of the surface to p; `face` receives its triangle, `normal` that
  /// triangle's unit normal.
  Eigen::Vector3d closestPoint(const Eigen::Vector3d& p, int& face, Eigen::Vector3d& normal) const;

  /// The closest point among the faces around `face` (those sharing a corner with it), walking to
  /// the best of them until it stays: the nearest point on the sheet of surface the point was on,
  /// found in one triangle test when the point is above the inside of `face`, farther from its
  /// edges than its height, and no face at the corners of `face` reaches over it (the common case
  /// in smoothing; the walk gives the same then), else in a few dozen (the walk ends as soon as
  /// the face it reaches is such a face, for the same reason). Without a face (-1) it is
  /// closestPoint(). Several threads may query at once (the faces' neighbour lists are made once,
  /// under std::call_once; what it measures of a face is kept atomically).
  Eigen::Vector3d closestPointNear(const Eigen::Vector3d& p,
    int& face,
    Eigen::Vector3d& normal) const;

  /// The indices of `points` in the order of the grid's cells they fall in (ties by index):
  /// queries made in that order find their cells and faces in cache, where a mesh's vertex order
  /// (of a subdivided mesh, say) jumps about the surface.
  std::vector<int> queryOrder(const std::vector<Eigen::Vector3d>& points) const;

private:
  /// The grid cell holding p.
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;

  const SurfaceMesh& Mesh;
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();
  double CellSize = 1.0;
  std::vector<std::int64_t> CellKeys; ///< occupied cells, increasing
  std::vector<int> CellStart;         ///< CSR over CellKeys
  std::vector<int> CellFaces;
  /// Every face's corner positions, side by side (the mesh's rows are strided in memory).
  std::vector<std::array<Eigen::Vector3d, 3>> Corners;
  std::vector<int> VertexFaceStart; ///< CSR: the faces at every vertex
  std::vector<int> VertexFaces;
  /// Whether no face at the corners of face f reaches over it (seen along its normal); see
  /// closestPointNear. Measured when first asked (by any thread: the answer is the same).
  bool unshadowed(int f) const;
  std::unique_ptr<std::atomic<signed char>[]> Unshadowed; ///< per face: 1, 0, or -1 not yet
  /// The faces sharing a corner with face f, f among them, each once, in increasing order. Every
  /// face's are listed at the first call (once, whichever thread makes it), in one array: listing
  /// each face's when first asked, in a vector of its own under a lock, was a twentieth of a
  /// 288K-vertex input's run; projectors that only answer closestPoint() never list them.
  struct FaceRange
  {
    const int* First;
    const int* Last;
    const int* begin() const { return this->First; }
    const int* end() const { return this->Last; }
  };
  FaceRange facesAround(int f) const;
  void listFacesAround() const;
  mutable std::once_flag FacesAroundListed;
  mutable std::vector<int> FacesAroundStart, FacesAround; ///< CSR
  /// Per face, a ball holding it (its centroid, and its farthest corner's distance from that): no
  /// point of the face is nearer a query than the ball.
  std::vector<Eigen::Vector3d> BallCenter;
  std::vector<double> BallRadius;
};

/// The closest point to p of triangle (a, b, c).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p,
  const Eigen::Vector3d& a,
  const Eigen::Vector3d& b,
  const Eigen::Vector3d& c);

/// The closest point to p of a polyline (at least one point).
Eigen::Vector3d closestPointOnPolyline(const std::vector<Eigen::Vector3d>& line,
  const Eigen::Vector3d& p);

/// The closest point to p of the stretch of a polyline within arc length `reach` of `from` (a
/// point on it), both ways, around a closed polyline (last point equal to the first): a point
/// sliding along a curve toward p stays on its stretch, rather than jumping to another that
/// happens to pass closer (a curve looping around a hole, or turning back on itself).
Eigen::Vector3d closestPointOnPolylineNear(const std::vector<Eigen::Vector3d>& line,
  const Eigen::Vector3d& from,
  const Eigen::Vector3d& p,
  double reach);

/// The point a fraction t of the arc length from `from` to `to` (points on a polyline) along it,
/// the shorter way round a closed one: points spread along a stretch of curve stay in order on
/// it, where the closest points to a chord between its ends may pile up at a bend.
Eigen::Vector3d pointAlongPolyline(const std::vector<Eigen::Vector3d>& line,
  const Eigen::Vector3d& from,
  const Eigen::Vector3d& to,
  double t);

} // namespace tqm

#endif
