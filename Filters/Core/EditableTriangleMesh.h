// EditableTriangleMesh: a triangle mesh that can be cut along edges and refined by edge splits,
// for building the patch layout.
//
// Faces carry what the layout needs: the cell or patch (Region) and the piece of it mapped onto a
// plane (Sector) they lie in, the
// input face they come from (Origin) and a plane position per corner (UV; a vertex on a cut has
// different positions on either side). Faces of a region are *joined* across an edge when both
// contain it and the caller's separator does not cut it; localDisk() turns a set of faces into a
// separate mesh, one local vertex per fan of joined corners, so a vertex on a cut is repeated
// once per side.
#ifndef tqm_EditableTriangleMesh_h
#define tqm_EditableTriangleMesh_h

#include "EdgeKey.h"
#include "Status.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <unordered_set>
#include <vector>

namespace tqm
{
class MeanValueCache;

/// The cross product of two plane vectors (its one component): twice the signed area they span.
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/// A set of edges, as unordered vertex pairs.
class EdgeSet
{
public:
  void insert(int a, int b)
  {
    this->Keys.insert(edgeKey(a, b));
    const size_t needed = static_cast<size_t>(std::max(a, b)) + 1;
    if (this->Touched.size() < needed)
    {
      this->Touched.resize(needed, 0);
    }
    this->Touched[a] = this->Touched[b] = 1;
  }
  /// Most queries are edges far from the set (cuts are curves on a surface): the per-vertex test
  /// answers those without hashing.
  bool contains(int a, int b) const
  {
    return touched(a) && touched(b) && this->Keys.count(edgeKey(a, b)) > 0;
  }

private:
  bool touched(int v) const
  {
    return static_cast<size_t>(v) < this->Touched.size() && this->Touched[v];
  }
  std::unordered_set<std::uint64_t> Keys;
  std::vector<char> Touched; ///< per vertex: an end of an edge in the set
};

/// A set of faces cut out of the mesh as a disk of its own.
struct LocalDisk
{
  std::vector<int> Faces;                  ///< mesh faces
  std::vector<std::array<int, 3>> Corners; ///< per face: local vertices
  std::vector<int> VertexOrigin;           ///< local vertex -> mesh vertex
  std::vector<int> Boundary;               ///< the boundary loop, local vertices, face direction
};

class EditableTriangleMesh
{
public:
  std::vector<Eigen::Vector3d> Positions;
  std::vector<std::array<int, 3>> Faces;
  std::vector<std::array<Eigen::Vector2d, 3>> UV;
  std::vector<int> Region, Sector, Origin;

  int vertexCount() const { return static_cast<int>(this->Positions.size()); }
  int faceCount() const { return static_cast<int>(this->Faces.size()); }
  const std::vector<int>& vertexFaces(int v) const { return this->VertexFaces[v]; }

  int addVertex(const Eigen::Vector3d& position);
  int addFace(const std::array<int, 3>& corners, int region, int origin);
  /// The corner of face f at vertex v (0, 1 or 2), or -1.
  int corner(int f, int v) const;
  /// The plane position of vertex v in face f.
  const Eigen::Vector2d& uv(int f, int v) const { return this->UV[f][this->corner(f, v)]; }
  /// The face other than f that contains edge (a, b), or -1.
  int across(int f, int a, int b) const;
  /// Splits edge (q, r) at q + t (r - q), and the faces on it through their opposite corners;
  /// returns the new vertex. New faces copy the region, sector, origin of the face they split.
  int splitEdge(int q, int r, double t);

  /// Traces the straight chord from vertex `from` to vertex `to` in the plane positions (UV) of
  /// the faces of sector `sector`, splitting the edges it crosses, and appends the vertices it
  /// passes to `path`. It snaps to an existing vertex only where that vertex is not protected
  /// (`protectedVertex`, grown with the mesh; the path's vertices become protected).
  Status traceChord(int sector,
    int from,
    int to,
    std::vector<char>& protectedVertex,
    std::vector<int>& path);

  /// The positions of a disk's local vertices.
  std::vector<Eigen::Vector3d> positionsOf(const LocalDisk& disk) const;
  /// Maps a disk cut out of this mesh onto the unit circle (its boundary by arc length from
  /// disk.Boundary[0], the inside by symmetrized mean value weights) and stores the map as the
  /// UV of its faces, which become sector `sector`. With a cache, a map it holds is reused.
  Status mapOntoCircle(const LocalDisk& disk, int sector, MeanValueCache* cache = nullptr);

  /// The connected pieces of a set of faces, joined across edges the separator does not cut.
  std::vector<std::vector<int>> components(const std::vector<int>& faces,
    const std::function<bool(int, int)>& separated) const;
  /// Cuts a set of faces out as a separate mesh and checks that it is a disk (connected, one
  /// boundary loop, Euler characteristic 1).
  Status localDisk(const std::vector<int>& faces,
    const std::function<bool(int, int)>& separated,
    LocalDisk& disk) const;

private:
  /// Marks the faces of a set in FaceMark (-1; -2 elsewhere) for constant-time membership;
  /// unmarkFaces() restores it, so each call costs the size of its set, not of the mesh.
  std::vector<int>& markFaces(const std::vector<int>& faces) const;
  void unmarkFaces(const std::vector<int>& faces) const;

  /// The face other than f on edge (a, b), found from a's faces.
  int searchAcross(int f, int a, int b) const;
  /// Sets face f's neighbours, and theirs back to f, from the faces at its vertices.
  void link(int f);

  std::vector<std::vector<int>> VertexFaces;
  /// Per face and corner c: the face across the edge from corner c to corner c + 1, or -1.
  std::vector<std::array<int, 3>> Neighbors;
  mutable std::vector<int> FaceMark;
};

} // namespace tqm

#endif
