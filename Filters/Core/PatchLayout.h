// PatchLayout: the map from the surface onto its base triangulation T (the paper's sections 4.2
// and 4.3), built so that the paths between base vertices cannot cross.
//
// 1. The surface is refined along the partition T was read from (see BaseTriangulation.h): edges
//    whose ends lie in different cells are split at their midpoints, faces with three labels at
//    their centroids, so every face lies in one cell and cells meet along edges.
// 2. A feature-curve edge of T uses the curve's own path, which runs from its first end through
//    that end's cell, crosses into the other end's cell at its midpoint, and goes on to its last
//    end. Every other edge of T (a, b) gets a gate: the vertex halfway along the interface of the
//    cells of a and b.
// 3. Each cell is a disk. Cut along its curve paths, it falls into sectors that are disks too;
//    each is mapped onto the unit circle by mean value coordinates (convex boundary, so the map is
//    one-to-one), and the path from the base vertex to every gate in the sector is the straight
//    chord there, traced through the triangles, which are split where it crosses their edges.
//    Chords from one point of a convex domain meet nowhere else, so the paths of one cell meet
//    only at its base vertex, and paths of different cells meet only at gates.
// 4. The paths cut the surface into one disk per triangle of T, the one around the point where its
//    three cells meet; each is parametrized onto its base triangle by mean value coordinates, the
//    three paths placed by arc length on its sides (interior edges joining two vertices of one
//    side are split first, so the map is one-to-one). Before that, T's edges across from patch
//    corners wider than a given angle are flipped where that helps (WideCornerFlips): T is then no
//    longer quite the dual of the cells.
// Every step checks what the next relies on and fails with a message naming the cell, edge or
// triangle of T concerned.
#ifndef tqm_PatchLayout_h
#define tqm_PatchLayout_h

#include "BaseTriangulation.h"
#include "ParallelFor.h"
#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <vector>

namespace tqm
{
class MeanValueCache;

struct PatchLayout
{
  /// The refined surface: the mesh's vertices first (same ids), then the new ones.
  std::vector<Eigen::Vector3d> Positions;
  std::vector<std::array<int, 3>> Faces;
  std::vector<int> FaceOrigin; ///< per face: the mesh face it lies in
  std::vector<int> FacePatch;  ///< per face: the triangle of T whose patch it is in
  /// Per edge of T: its path, refined-surface vertices from T.Edges[e][0] to T.Edges[e][1].
  std::vector<std::vector<int>> EdgePaths;

  /// Patch vertices: a refined-surface vertex once per patch it is in, so every patch is its own
  /// disk.
  std::vector<int> PatchVertexOrigin;
  /// Per patch vertex: barycentric coordinates in its base triangle (weights of its three
  /// corners, in the order of T.Triangles).
  Eigen::MatrixX3d PatchVertexCoordinates;
  /// Per face: its corners as patch vertices.
  std::vector<std::array<int, 3>> PatchFaces;
  /// Faces whose image in their base triangle has zero or negative area (zero when bijective).
  int InvertedFaceCount = 0;
  /// Smallest image area relative to the base triangle's.
  double SmallestRelativeArea = 0.0;
  /// Edges of T flipped to split wide patch corners.
  int Flips = 0;
};

/// Builds the patch layout of a valid base triangulation.
/// @param[in] mesh  the surface T was read from
/// @param[in] features  its features
/// @param[in] labeling  the base-vertex labelling
/// @param[in,out] T  the base triangulation (valid: extractBaseTriangulation found no problem);
///   its flipped edges and triangles change
/// @param[out] layout  the refined surface, paths, patches and their parametrization
/// @param[in] flipAngle  patch corners wider than this (radians) are split by flips where they
///   can (WideCornerFlips); infinity: no flips, T stays the dual of the cells
/// @param[in,out] cache  when given, the mean value maps of cells and patches the previous build
///   (with this cache) had too are reused, not computed again
/// @param[in] parallel  runs the patches' maps (the result does not depend on it)
Status buildPatchLayout(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const BaseVertexLabeling& labeling,
  BaseTriangulation& T,
  PatchLayout& layout,
  double flipAngle = std::numeric_limits<double>::infinity(),
  MeanValueCache* cache = nullptr,
  const ParallelExecutor& parallel = {});

} // namespace tqm

#endif
