// BaseDomain: the base triangulation T with the map from the surface onto it, as stage 3 reads
// them (vtkBaseTriangulation's two outputs): it places points given on T onto the surface.
//
// A point at a base vertex is that vertex; a point on an edge of T at fraction s of its length is
// the point at arc length s along the edge's path (patches placed their sides by arc length, so
// both patches of an edge agree exactly, and a curve edge's points lie on the curve); a point
// inside a triangle of T is found in that patch's parametrization (a uniform grid of buckets over
// the base triangle) and interpolated linearly.
#ifndef tqm_BaseDomain_h
#define tqm_BaseDomain_h

#include "PatchLayout.h"
#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <map>
#include <vector>

namespace tqm
{

class BaseDomain
{
public:
  // T
  std::vector<Eigen::Vector3d> Vertices;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::array<int, 2>> Edges; ///< smaller vertex first
  std::vector<int> EdgeCurve;            ///< per edge: the curve segment, -1 free, -2 boundary
  // The patches: separate disks, one per triangle.
  std::vector<Eigen::Vector3d> PatchPoints;
  std::vector<Eigen::Vector3d> PatchCoordinates; ///< barycentric, in the triangle's corner order
  std::vector<std::array<int, 3>> PatchFaces;
  std::vector<int> PatchFaceTriangle;

  /// Builds the lookup structures and the edges' paths; fails naming the triangle whose patch is
  /// not a disk bounded by its three sides.
  Status prepare();

  /// The edge joining base vertices a and b, or -1.
  int findEdge(int a, int b) const;
  /// Per edge, the length of its path on the surface.
  std::vector<double> edgeLengths() const;
  /// The point at fraction s of edge (Edges[e][0] -> Edges[e][1]) along its path.
  Eigen::Vector3d edgePoint(int e, double s) const;
  /// The point of triangle t with barycentric coordinates w.
  Eigen::Vector3d insidePoint(int t, const Eigen::Vector3d& w) const;
  /// Per triangle of T, its patch's angles at its three corners (in its corner order), as the
  /// surface has them: the sums of the patch faces' angles there. Unlike the straight triangle's,
  /// a corner of more than 180 degrees shows.
  std::vector<std::array<double, 3>> cornerAngles() const;

private:
  struct PatchIndex
  {
    std::vector<int> Faces;
    int Resolution = 1;
    std::vector<std::vector<int>> Buckets; ///< Resolution^2 buckets of faces
  };
  std::vector<PatchIndex> Patches;
  std::vector<std::vector<Eigen::Vector3d>> Paths; ///< per edge, from Edges[e][0]
  std::vector<std::vector<double>> PathLength;     ///< per edge, cumulative
  std::map<std::pair<int, int>, int> EdgeIndex;
};

/// The domain of stage 2's results (what vtkBaseTriangulation's outputs hold), prepared.
Status baseDomainFromLayout(const SurfaceMesh& mesh,
  const BaseTriangulation& T,
  const PatchLayout& layout,
  BaseDomain& domain);

} // namespace tqm

#endif
