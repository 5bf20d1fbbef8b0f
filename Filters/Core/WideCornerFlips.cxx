#include "WideCornerFlips.h"

#include "CornerAngle.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace tqm
{

namespace
{
/// A flip merges the corners at the ends of the old edge: they must stay this much narrower than
/// the corner it splits, and below the limit. Smoothing mends patch corners of 150-160 degrees
/// better than the valences a flip changes: it pays only where it clearly narrows the widest
/// corner.
constexpr double MergedCornerMargin = 30.0 * M_PI / 180.0;
constexpr double MergedCornerLimit = 130.0 * M_PI / 180.0;

/// Adds the angles of `faces` at the corners of their patches to `angles`.
void addCornerAngles(const std::vector<Eigen::Vector3d>& positions,
  const std::vector<std::array<int, 3>>& faces,
  const std::vector<int>& facePatch,
  const BaseTriangulation& T,
  const std::vector<int>& which,
  std::vector<std::array<double, 3>>& angles)
{
  for (int f : which)
  {
    const int t = facePatch[f];
    const auto& c = faces[f];
    for (int k = 0; k < 3; ++k)
    {
      const int corner = T.Vertices[T.Triangles[t][k]].MeshVertex;
      for (int j = 0; j < 3; ++j)
      {
        if (c[j] == corner)
        {
          angles[t][k] +=
            cornerAngle(positions[c[j]], positions[c[(j + 1) % 3]], positions[c[(j + 2) % 3]]);
        }
      }
    }
  }
}

/// T with, per edge, its two triangles, and per base vertex its edge count and whether it is on
/// the boundary, or on a curve or the boundary: what deciding a flip needs.
struct EdgeTriangles
{
  std::vector<std::array<int, 2>> Triangles; ///< per edge; -1 where there is none
  std::vector<int> Valence;
  std::vector<char> OnBoundary, OnCurve;

  explicit EdgeTriangles(const BaseTriangulation& T)
    : Triangles(T.Edges.size(), { -1, -1 })
    , Valence(T.Vertices.size(), 0)
    , OnBoundary(T.Vertices.size(), 0)
    , OnCurve(T.Vertices.size(), 0)
  {
    for (size_t t = 0; t < T.Triangles.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int e = T.findEdge(T.Triangles[t][k], T.Triangles[t][(k + 1) % 3]);
        this->Triangles[e][this->Triangles[e][0] < 0 ? 0 : 1] = static_cast<int>(t);
      }
    }
    for (size_t e = 0; e < T.Edges.size(); ++e)
    {
      for (int end : T.Edges[e])
      {
        ++this->Valence[end];
        this->OnBoundary[end] = this->OnBoundary[end] || T.EdgeOnBoundary[e];
        this->OnCurve[end] = this->OnCurve[end] || T.EdgeOnBoundary[e] || T.EdgeFeature[e] >= 0;
      }
    }
  }
};

/// The corner of triangle `t` at base vertex `v` (0, 1 or 2), or -1.
int cornerOf(const BaseTriangulation& T, int t, int v)
{
  const auto& c = T.Triangles[t];
  return c[0] == v ? 0 : c[1] == v ? 1 : c[2] == v ? 2 : -1;
}

/// A flip of the edge opposite corner k of triangle t1: t1 = (b, c, a), the wide corner b, and
/// t2 = (a, c, d) across edge (c, a) become (b, c, d) and (b, d, a).
struct Flip
{
  int T1 = -1, T2 = -1, Edge = -1;
  int A = -1, B = -1, C = -1, D = -1;
};

/// The flip that splits corner k of triangle t, when it is allowed (see the header).
bool allowedFlip(const BaseTriangulation& T,
  const EdgeTriangles& adjacency,
  const std::vector<char>& fixed,
  const std::vector<std::array<double, 3>>& angles,
  int t,
  int k,
  Flip& flip)
{
  const auto& corners = T.Triangles[t];
  flip.T1 = t;
  flip.B = corners[k];
  flip.C = corners[(k + 1) % 3];
  flip.A = corners[(k + 2) % 3];
  flip.Edge = T.findEdge(flip.C, flip.A);
  const int e = flip.Edge;
  if (fixed[e] || T.EdgeFeature[e] >= 0 || T.EdgeOnBoundary[e])
  {
    return false;
  }
  const auto& two = adjacency.Triangles[e];
  flip.T2 = two[0] == t ? two[1] : two[0];
  if (flip.T2 < 0)
  {
    return false;
  }
  const int ka = cornerOf(T, flip.T2, flip.A), kc = cornerOf(T, flip.T2, flip.C);
  flip.D = T.Triangles[flip.T2][3 - ka - kc];
  if (flip.D == flip.B || T.findEdge(flip.B, flip.D) >= 0)
  {
    return false;
  }
  // Smooth surfaces are better served by sites (the site insertion before): flip only next to
  // curves and boundaries.
  if (!adjacency.OnCurve[flip.A] && !adjacency.OnCurve[flip.B] && !adjacency.OnCurve[flip.C] &&
    !adjacency.OnCurve[flip.D])
  {
    return false;
  }
  for (int end : { flip.A, flip.C })
  {
    if (adjacency.Valence[end] - 1 < (adjacency.OnBoundary[end] ? 2 : 3))
    {
      return false;
    }
  }
  const double wide = angles[t][k];
  const double atA = angles[t][(k + 2) % 3] + angles[flip.T2][ka];
  const double atC = angles[t][(k + 1) % 3] + angles[flip.T2][kc];
  return std::max(atA, atC) < std::min(wide - MergedCornerMargin, MergedCornerLimit);
}

/// The allowed flip that splits the widest corner wider than `wideAngle`, if any.
bool widestFlip(const BaseTriangulation& T,
  const std::vector<char>& fixed,
  const std::vector<std::array<double, 3>>& angles,
  double wideAngle,
  Flip& best)
{
  const EdgeTriangles adjacency(T);
  double widest = wideAngle;
  best = Flip();
  for (size_t t = 0; t < T.Triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      Flip flip;
      if (angles[t][k] > widest &&
        allowedFlip(T, adjacency, fixed, angles, static_cast<int>(t), k, flip))
      {
        widest = angles[t][k];
        best = flip;
      }
    }
  }
  return best.T1 >= 0;
}

/// Applies a flip to the surface: the chord from B to D across the disk of the two patches, which
/// then become the patches of (B, C, D) and (B, D, A). Returns the chord in `chord`.
Status cutAlongChord(EditableTriangleMesh& surface,
  const BaseTriangulation& T,
  const std::vector<std::vector<int>>& edgePaths,
  const Flip& flip,
  std::vector<std::vector<int>>& patchFaces,
  int sector,
  std::vector<int>& chord)
{
  std::vector<int> faces = patchFaces[flip.T1];
  faces.insert(faces.end(), patchFaces[flip.T2].begin(), patchFaces[flip.T2].end());
  // No other path enters the two patches, and the old edge's path is to go: nothing inside them
  // separates faces.
  LocalDisk disk;
  Status st = surface.localDisk(
    faces, [](int, int) { return false; }, disk);
  if (!st)
  {
    return Status::Error("its two patches do not make a disk: " + st.message());
  }
  st = surface.mapOntoCircle(disk, sector);
  if (!st)
  {
    return Status::Error("its two patches cannot be mapped: " + st.message());
  }
  // The chord may pass through the old path's inner vertices, nowhere near the others.
  std::vector<char> protectedVertex(surface.vertexCount(), 0);
  for (size_t e = 0; e < edgePaths.size(); ++e)
  {
    const auto& path = edgePaths[e];
    for (size_t i = 0; i < path.size(); ++i)
    {
      const bool inner = i > 0 && i + 1 < path.size();
      protectedVertex[path[i]] =
        protectedVertex[path[i]] || !(static_cast<int>(e) == flip.Edge && inner);
    }
  }
  const int before = surface.faceCount();
  const int from = T.Vertices[flip.B].MeshVertex, to = T.Vertices[flip.D].MeshVertex;
  chord.clear();
  st = surface.traceChord(sector, from, to, protectedVertex, chord);
  if (!st)
  {
    return Status::Error("the new path cannot be traced: " + st.message());
  }
  for (int f = before; f < surface.faceCount(); ++f)
  {
    faces.push_back(f); // the chord splits only faces of the two patches
  }
  EdgeSet cut;
  for (size_t i = 0; i + 1 < chord.size(); ++i)
  {
    cut.insert(chord[i], chord[i + 1]);
  }
  const auto sides = surface.components(faces, [&](int a, int b) { return cut.contains(a, b); });
  const auto touches = [&](const std::vector<int>& side, int base)
  {
    const int v = T.Vertices[base].MeshVertex;
    return std::any_of(side.begin(), side.end(), [&](int f) { return surface.corner(f, v) >= 0; });
  };
  if (sides.size() != 2 || touches(sides[0], flip.A) == touches(sides[0], flip.C) ||
    touches(sides[1], flip.A) == touches(sides[1], flip.C))
  {
    return Status::Error("the new path does not cut its two patches in two");
  }
  const bool firstAtC = touches(sides[0], flip.C);
  patchFaces[flip.T1] = sides[firstAtC ? 0 : 1]; // (B, C, D)
  patchFaces[flip.T2] = sides[firstAtC ? 1 : 0]; // (B, D, A)
  for (int t : { flip.T1, flip.T2 })
  {
    for (int f : patchFaces[t])
    {
      surface.Region[f] = t;
    }
  }
  return Status();
}

/// Puts T's edges back in increasing order after a flip changed one's ends, carrying what goes with
/// them along.
void sortEdges(BaseTriangulation& T,
  std::vector<std::vector<int>>& edgePaths,
  std::vector<char>& fixed)
{
  std::vector<int> order(T.Edges.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return T.Edges[i] < T.Edges[j]; });
  const auto permute = [&order](auto& values)
  {
    auto old = values;
    for (size_t i = 0; i < order.size(); ++i)
    {
      values[i] = std::move(old[order[i]]);
    }
  };
  permute(T.Edges);
  permute(T.EdgeFeature);
  permute(T.EdgeOnBoundary);
  permute(edgePaths);
  permute(fixed);
}
} // namespace

std::vector<std::array<double, 3>> patchCornerAngles(const std::vector<Eigen::Vector3d>& positions,
  const std::vector<std::array<int, 3>>& faces,
  const std::vector<int>& facePatch,
  const BaseTriangulation& T)
{
  std::vector<std::array<double, 3>> angles(T.Triangles.size(), { 0.0, 0.0, 0.0 });
  std::vector<int> all(faces.size());
  std::iota(all.begin(), all.end(), 0);
  addCornerAngles(positions, faces, facePatch, T, all, angles);
  return angles;
}

bool hasWideCornerFlip(const BaseTriangulation& T,
  const std::vector<std::array<double, 3>>& angles,
  double wideAngle)
{
  Flip flip;
  return widestFlip(T, std::vector<char>(T.Edges.size(), 0), angles, wideAngle, flip);
}

Status flipWideCorners(EditableTriangleMesh& surface,
  BaseTriangulation& T,
  std::vector<std::vector<int>>& edgePaths,
  double wideAngle,
  int& flips)
{
  flips = 0;
  std::vector<std::array<double, 3>> angles =
    patchCornerAngles(surface.Positions, surface.Faces, surface.Region, T);
  std::vector<std::vector<int>> patchFaces(T.Triangles.size());
  for (int f = 0; f < surface.faceCount(); ++f)
  {
    patchFaces[surface.Region[f]].push_back(f);
  }
  int sector = 0;
  for (int s : surface.Sector)
  {
    sector = std::max(sector, s + 1);
  }
  std::vector<char> fixed(T.Edges.size(), 0);
  for (size_t round = 0; round < T.Edges.size(); ++round)
  {
    Flip best;
    if (!widestFlip(T, fixed, angles, wideAngle, best))
    {
      break;
    }
    std::vector<int> chord;
    const Status st = cutAlongChord(surface, T, edgePaths, best, patchFaces, sector++, chord);
    if (!st)
    {
      return Status::Error("cannot flip edge (" + std::to_string(best.A) + ", " +
        std::to_string(best.C) + ") of T: " + st.message());
    }
    T.Triangles[best.T1] = { best.B, best.C, best.D };
    T.Triangles[best.T2] = { best.B, best.D, best.A };
    T.TriangleFace[best.T1] = T.TriangleFace[best.T2] = -1;
    if (best.B > best.D)
    {
      std::reverse(chord.begin(), chord.end());
    }
    T.Edges[best.Edge] = { std::min(best.B, best.D), std::max(best.B, best.D) };
    edgePaths[best.Edge] = chord;
    fixed[best.Edge] = 1;
    sortEdges(T, edgePaths, fixed);
    for (int t : { best.T1, best.T2 })
    {
      angles[t] = { 0.0, 0.0, 0.0 };
      addCornerAngles(surface.Positions, surface.Faces, surface.Region, T, patchFaces[t], angles);
    }
    ++flips;
  }
  return Status();
}

} // namespace tqm
