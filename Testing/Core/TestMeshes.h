// Meshes made in code for the core tests: a flat grid and a sphere, with known vertex positions.
#ifndef tqm_TestMeshes_h
#define tqm_TestMeshes_h

#include "FeatureSet.h"
#include "ParallelFor.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <atomic>
#include <vector>

namespace tqm::test
{

struct MeshData
{
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
};

/// An n x n grid of unit squares in the plane z = 0, each split along the same diagonal,
/// counter-clockwise seen from +z. Vertex (i, j) is i + (n + 1) * j at (i, j, 0).
MeshData grid(int n);

/// The vertices of grid(n) from (i0, j0) to (i1, j1) along a row, a column or a diagonal (edges
/// all).
std::vector<int> gridLine(int n, int i0, int j0, int i1, int j1);

/// The icosahedron subdivided `levels` times (20 * 4^levels triangles), projected onto the unit
/// sphere, outward oriented. It is not symmetric under the octahedral group, so sites near the six
/// axis points (use nearestVertex()) give no exact ties.
MeshData icosphere(int levels);

/// The surface of [-1, 1]^3 with n x n squares per face, each split into two triangles, outward.
MeshData cube(int n);

/// Index of the vertex nearest to p.
int nearestVertex(const Eigen::MatrixX3d& V, const Eigen::RowVector3d& p);

/// Six sites at the vertices nearest to the six axis points of the unit sphere.
FeatureInput octahedralSites(const Eigen::MatrixX3d& V);

/// The 12 edges of cube() as curves, each from its corner at -1 to its corner at +1.
FeatureInput cubeEdgeCurves(const MeshData& box);

/// V - E + F of a quad mesh of `points` points, and whether every edge is used at most once in
/// each direction (oriented, manifold).
int quadMeshEulerCharacteristic(int points,
  const std::vector<std::array<int, 4>>& quads,
  bool& oriented);

/// Builds a SurfaceMesh and fails the current test if that fails.
SurfaceMesh buildMesh(const MeshData& data);

/// An executor of three threads, each taking every third range of `grain`, from the last back (an
/// order far from the serial one); `ranges` counts the ranges run.
ParallelExecutor threeThreadsBackwards(std::atomic<int>& ranges);

} // namespace tqm::test

#endif
