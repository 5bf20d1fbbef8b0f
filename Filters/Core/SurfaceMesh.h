// SurfaceMesh: an indexed triangle mesh with the adjacency the algorithms need.
//
// Vocabulary: a *vertex* is a row of V, a *face* (triangle) a row of F, an *edge* an unordered pair
// of vertices used by one face (boundary edge) or two faces (interior edge). The corners of face f
// are F(f, 0..2); the edge of face f *at corner c* joins corners c and c+1 (mod 3).
//
// build() checks the invariants every stage relies on and fails with a message naming the element:
//  - every coordinate is finite;
//  - every index is a valid vertex and no face repeats a vertex (no topologically degenerate
//    faces);
//  - every edge has one or two faces (edge-manifold);
//  - every vertex is used by a face (no unreferenced vertices).
// Consistent orientation is measured, not required (orientedConsistently()). Input surfaces are
// also checked with checkDistinctPositions() and checkManifoldVertices() (meshes made inside, such
// as a triangulated quad mesh, may have coincident points).
#ifndef tqm_SurfaceMesh_h
#define tqm_SurfaceMesh_h

#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace tqm
{

class SurfaceMesh
{
public:
  /// Builds the adjacency of the mesh (V, F).
  /// @param[in] V  #V by 3 vertex positions
  /// @param[in] F  #F by 3 vertex indices per face
  /// @param[out] mesh  the mesh; unchanged when the status is an error
  static Status build(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, SurfaceMesh& mesh);

  /// Fails, naming them, when two vertices are at one position: an input surface torn there (an
  /// unstitched seam, holes' rims that touch), whose two sides the cells and patches would treat
  /// as far apart. V must be finite (build() checks that).
  static Status checkDistinctPositions(const Eigen::MatrixX3d& V);

  /// Fails, naming it, when a vertex's triangles form more than one fan (sheets of surface that
  /// touch at a point: a bow tie), where every stage takes a vertex's neighbourhood for a disk or
  /// half-disk. Meshes made inside may have such points; input surfaces are checked.
  Status checkManifoldVertices() const;

  int vertexCount() const { return static_cast<int>(this->Positions.rows()); }
  int faceCount() const { return static_cast<int>(this->Faces.rows()); }
  int edgeCount() const { return static_cast<int>(this->Edges.size()); }

  const Eigen::MatrixX3d& positions() const { return this->Positions; }
  /// The positions as a list of points (for the code that works on point lists).
  std::vector<Eigen::Vector3d> vertexPositions() const;
  const Eigen::MatrixX3i& faces() const { return this->Faces; }

  /// The two vertices of edge e, smaller index first.
  const std::array<int, 2>& edgeVertices(int e) const { return this->Edges[e]; }
  /// The faces of edge e; the second is -1 on a boundary edge.
  const std::array<int, 2>& edgeFaces(int e) const { return this->EdgeFaceList[e]; }
  bool isBoundaryEdge(int e) const { return this->EdgeFaceList[e][1] < 0; }
  /// The edge of face f at corner c (joining corners c and c+1).
  int faceEdge(int f, int c) const { return this->FaceEdgeList[f][c]; }

  /// The neighbours of vertex v (vertices joined to it by an edge), in increasing order.
  const int* neighborsBegin(int v) const
  {
    return this->Neighbors.data() + this->NeighborOffsets[v];
  }
  const int* neighborsEnd(int v) const
  {
    return this->Neighbors.data() + this->NeighborOffsets[v + 1];
  }
  /// The edge joining v to its k-th neighbour.
  int neighborEdge(int v, int k) const { return this->NeighborEdges[this->NeighborOffsets[v] + k]; }
  /// The edge joining a and b, or -1.
  int findEdge(int a, int b) const;

  /// Boundary loops, each a cycle of vertices (first not repeated at the end), following the
  /// boundary edges in the direction of their faces.
  const std::vector<std::vector<int>>& boundaryLoops() const { return this->Loops; }

  /// Connected component of every vertex (0-based, numbered in order of their smallest vertex).
  const std::vector<int>& vertexComponents() const { return this->Components; }
  int componentCount() const { return this->ComponentCount; }

  /// True when every interior edge is traversed in opposite directions by its two faces.
  bool orientedConsistently() const { return this->MisorientedEdge < 0; }
  /// The first edge whose two faces traverse it in the same direction, or -1.
  int misorientedEdge() const { return this->MisorientedEdge; }
  /// A sentence naming the first such edge and its faces ("triangles 3 and 8 run through their
  /// edge (4, 9) the same way"); empty when the mesh is oriented consistently.
  std::string describeMisorientation() const;

  /// V - E + F.
  int eulerCharacteristic() const
  {
    return this->vertexCount() - this->edgeCount() + this->faceCount();
  }

  /// Length of the diagonal of the axis-aligned bounding box.
  double boundingBoxDiagonal() const;

private:
  void buildBoundaryLoops();
  void buildComponents();

  Eigen::MatrixX3d Positions;
  Eigen::MatrixX3i Faces;
  std::vector<std::array<int, 2>> Edges;
  std::vector<std::array<int, 2>> EdgeFaceList;
  std::vector<std::array<int, 3>> FaceEdgeList;
  std::vector<int> NeighborOffsets;
  std::vector<int> Neighbors;
  std::vector<int> NeighborEdges;
  std::vector<std::vector<int>> Loops;
  std::vector<int> Components;
  int ComponentCount = 0;
  int MisorientedEdge = -1;
};

} // namespace tqm

#endif
