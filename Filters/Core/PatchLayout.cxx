#include "PatchLayout.h"

#include "EditableTriangleMesh.h"
#include "MeanValueCache.h"
#include "WideCornerFlips.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tqm
{

namespace
{
/// Step 1: splits the faces into the pieces around their corners; a piece goes to its corner's
/// cell. Returns, per mesh edge and face, its midpoint and centroid vertex (or -1).
void refineAlongCells(const SurfaceMesh& mesh,
  const std::vector<int>& label,
  EditableTriangleMesh& refined,
  std::vector<int>& midpoint,
  std::vector<int>& centroid)
{
  const Eigen::MatrixX3d& V = mesh.positions();
  const Eigen::MatrixX3i& F = mesh.faces();
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    refined.addVertex(V.row(v).transpose());
  }
  midpoint.assign(mesh.edgeCount(), -1);
  for (int e = 0; e < mesh.edgeCount(); ++e)
  {
    const auto& ends = mesh.edgeVertices(e);
    if (label[ends[0]] != label[ends[1]])
    {
      midpoint[e] = refined.addVertex(0.5 * (V.row(ends[0]) + V.row(ends[1])).transpose());
    }
  }
  centroid.assign(mesh.faceCount(), -1);
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    const std::array<int, 3> v{ F(f, 0), F(f, 1), F(f, 2) };
    const std::array<int, 3> l{ label[v[0]], label[v[1]], label[v[2]] };
    // m[c]: the midpoint of the edge at corner c (joining corners c and c + 1).
    const std::array<int, 3> m{
      midpoint[mesh.faceEdge(f, 0)], midpoint[mesh.faceEdge(f, 1)], midpoint[mesh.faceEdge(f, 2)]
    };
    if (l[0] == l[1] && l[1] == l[2])
    {
      refined.addFace(v, l[0], f);
    }
    else if (l[0] != l[1] && l[1] != l[2] && l[2] != l[0])
    {
      const int c = centroid[f] =
        refined.addVertex((V.row(v[0]) + V.row(v[1]) + V.row(v[2])).transpose() / 3.0);
      for (int i = 0; i < 3; ++i)
      {
        refined.addFace({ v[i], m[i], c }, l[i], f);
        refined.addFace({ v[i], c, m[(i + 2) % 3] }, l[i], f);
      }
    }
    else
    {
      // Corner k is alone in its cell; the quad of the other two is split along its shorter
      // diagonal.
      const int k = l[(0 + 1) % 3] == l[(0 + 2) % 3] ? 0 : l[(1 + 1) % 3] == l[(1 + 2) % 3] ? 1 : 2;
      const int j = (k + 1) % 3, i = (k + 2) % 3;
      const int mkj = m[k], mik = m[i];
      refined.addFace({ v[k], mkj, mik }, l[k], f);
      const auto& P = refined.Positions;
      if ((P[mkj] - P[v[i]]).norm() <= (P[v[j]] - P[mik]).norm())
      {
        refined.addFace({ mkj, v[j], v[i] }, l[j], f);
        refined.addFace({ mkj, v[i], mik }, l[j], f);
      }
      else
      {
        refined.addFace({ mkj, v[j], mik }, l[j], f);
        refined.addFace({ v[j], v[i], mik }, l[j], f);
      }
    }
  }
}

/// Step 2: the vertex halfway (by length) along the interface of two cells, not at its ends.
Status interfaceGate(const EditableTriangleMesh& refined,
  const std::vector<std::pair<int, int>>& edges,
  int& gate)
{
  std::map<int, std::vector<int>> neighbors;
  for (const auto& [a, b] : edges)
  {
    neighbors[a].push_back(b);
    neighbors[b].push_back(a);
  }
  int start = -1;
  for (const auto& [v, n] : neighbors)
  {
    if (n.size() > 2)
    {
      return Status::Error("the interface branches at vertex " + std::to_string(v));
    }
    if (n.size() == 1 && start < 0)
    {
      start = v;
    }
  }
  if (start < 0)
  {
    return Status::Error("the interface is a closed loop");
  }
  std::vector<int> arc{ start };
  std::vector<double> along{ 0.0 };
  for (int previous = -1, v = start;;)
  {
    const auto& n = neighbors[v];
    const int next = n[0] != previous ? n[0] : (n.size() > 1 ? n[1] : -1);
    if (next < 0 || (n.size() == 1 && previous >= 0))
    {
      break;
    }
    along.push_back(along.back() + (refined.Positions[next] - refined.Positions[v]).norm());
    arc.push_back(next);
    previous = v;
    v = next;
  }
  if (arc.size() != neighbors.size())
  {
    return Status::Error("the interface is not one arc");
  }
  if (arc.size() < 3)
  {
    return Status::Error("the interface has no vertex between its ends");
  }
  size_t best = 1;
  for (size_t k = 1; k + 1 < arc.size(); ++k)
  {
    if (std::abs(along[k] - 0.5 * along.back()) < std::abs(along[best] - 0.5 * along.back()))
    {
      best = k;
    }
  }
  gate = arc[best];
  return Status();
}

/// The edges of the paths, and per vertex the paths through it (in increasing order), both made
/// afresh; fails where a path passes a vertex twice.
Status pathIncidence(const std::vector<std::vector<int>>& edgePaths,
  int vertexCount,
  EdgeSet& pathEdges,
  std::vector<std::vector<int>>& vertexPaths)
{
  pathEdges = EdgeSet();
  vertexPaths.assign(vertexCount, {});
  for (size_t e = 0; e < edgePaths.size(); ++e)
  {
    const auto& path = edgePaths[e];
    for (size_t k = 0; k < path.size(); ++k)
    {
      vertexPaths[path[k]].push_back(static_cast<int>(e));
      if (k > 0)
      {
        pathEdges.insert(path[k - 1], path[k]);
      }
    }
  }
  for (auto& paths : vertexPaths)
  {
    std::sort(paths.begin(), paths.end());
    if (paths.size() > 1 && std::adjacent_find(paths.begin(), paths.end()) != paths.end())
    {
      return Status::Error("a path passes a vertex twice");
    }
  }
  return Status();
}

std::string edgeName(const BaseTriangulation& T, int e)
{
  return "edge (" + std::to_string(T.Edges[e][0]) + ", " + std::to_string(T.Edges[e][1]) + ") of T";
}

} // namespace

Status buildPatchLayout(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const BaseVertexLabeling& labeling,
  BaseTriangulation& T,
  PatchLayout& layout,
  double flipAngle,
  MeanValueCache* cache,
  const ParallelExecutor& parallel)
{
  layout = PatchLayout();
  if (cache)
  {
    cache->nextBuild();
  }
  for (size_t t = 0; t < T.Triangles.size(); ++t)
  {
    if (T.TriangleFace[t] < 0)
    {
      return Status::Error("triangle " + std::to_string(t) +
        " of T was made by an edge flip: the layout needs T as the dual of the cells");
    }
  }
  const std::vector<int>& label = labeling.Label;
  const int nb = static_cast<int>(T.Vertices.size());
  const int ne = static_cast<int>(T.Edges.size());

  // 1. Refine along the cells.
  EditableTriangleMesh refined;
  std::vector<int> midpoint, centroid;
  refineAlongCells(mesh, label, refined, midpoint, centroid);

  // 2. Curve paths through their midpoints, and gates: per edge of T, the vertex where its path
  // crosses from one cell into the other; spokes: per edge and end, the path from that end's base
  // vertex to the gate.
  std::vector<int> gate(ne, -1);
  std::vector<std::array<std::vector<int>, 2>> spoke(ne);
  EdgeSet curveEdges;
  for (int e = 0; e < ne; ++e)
  {
    const int i = T.EdgeFeature[e];
    if (i < 0)
    {
      continue;
    }
    const std::vector<int>& path = features.Features[i].Vertices;
    const auto& ends = labeling.FeatureEnds[i];
    int crossing = -1;
    for (size_t k = 0; k + 1 < path.size(); ++k)
    {
      if (label[path[k]] != label[path[k + 1]])
      {
        crossing = crossing < 0 ? static_cast<int>(k) : -2;
      }
    }
    if (crossing < 0 || label[path.front()] != ends[0] || label[path.back()] != ends[1])
    {
      return Status::Error(features.describe(i) +
        " does not go from the cell of its first end straight into that of its last end");
    }
    gate[e] = midpoint[mesh.findEdge(path[crossing], path[crossing + 1])];
    // The spoke of the first end of edge e is the spoke of the feature's first end if they agree.
    const int side = ends[0] == T.Edges[e][0] ? 0 : 1;
    std::vector<int> first(path.begin(), path.begin() + crossing + 1);
    std::vector<int> last(path.rbegin(), path.rend() - crossing - 1);
    first.push_back(gate[e]);
    last.push_back(gate[e]);
    spoke[e][side] = first;
    spoke[e][1 - side] = last;
    for (const auto& s : spoke[e])
    {
      for (size_t k = 0; k + 1 < s.size(); ++k)
      {
        curveEdges.insert(s[k], s[k + 1]);
      }
    }
  }
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> interfaces;
  for (int f = 0; f < refined.faceCount(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = refined.Faces[f][c], b = refined.Faces[f][(c + 1) % 3];
      const int g = refined.across(f, a, b);
      if (g >= 0 && refined.Region[f] < refined.Region[g])
      {
        interfaces[{ refined.Region[f], refined.Region[g] }].emplace_back(a, b);
      }
    }
  }
  for (int e = 0; e < ne; ++e)
  {
    if (gate[e] >= 0)
    {
      continue;
    }
    const Status st = interfaceGate(refined, interfaces[{ T.Edges[e][0], T.Edges[e][1] }], gate[e]);
    if (!st)
    {
      return Status::Error("cannot place the path of " + edgeName(T, e) + ": " + st.message());
    }
  }

  // 3. Per cell and sector: the mean value map onto the circle, and the chords to the gates.
  std::vector<std::vector<int>> cellFaces(nb);
  for (int f = 0; f < refined.faceCount(); ++f)
  {
    cellFaces[refined.Region[f]].push_back(f);
  }
  std::vector<std::vector<int>> cellEdges(nb);
  for (int e = 0; e < ne; ++e)
  {
    cellEdges[T.Edges[e][0]].push_back(e);
    cellEdges[T.Edges[e][1]].push_back(e);
  }
  std::vector<char> protectedVertex(refined.vertexCount(), 0);
  for (int e = 0; e < ne; ++e)
  {
    for (const auto& s : spoke[e])
    {
      for (int v : s)
      {
        protectedVertex[v] = 1;
      }
    }
  }
  const auto cutByCurves = [&](int a, int b) { return curveEdges.contains(a, b); };
  int sectorCount = 0;
  for (int b = 0; b < nb; ++b)
  {
    const int center = T.Vertices[b].MeshVertex;
    for (const std::vector<int>& faces : refined.components(cellFaces[b], cutByCurves))
    {
      const std::string where = "the cell of base vertex " + std::to_string(b);
      LocalDisk disk;
      Status st = refined.localDisk(faces, cutByCurves, disk);
      if (!st)
      {
        return Status::Error(where + " (cut along its curves) cannot be mapped: " + st.message());
      }
      int centerLocal = -1, centerCopies = 0;
      for (size_t l = 0; l < disk.VertexOrigin.size(); ++l)
      {
        if (disk.VertexOrigin[l] == center)
        {
          centerCopies += centerLocal >= 0;
          centerLocal = static_cast<int>(l);
        }
      }
      if (centerLocal < 0 || centerCopies > 0)
      {
        return Status::Error(where + " has a piece that its base vertex is not a corner of");
      }
      // Start the circle at the base vertex when it is on the boundary.
      auto& loop = disk.Boundary;
      const auto at = std::find(loop.begin(), loop.end(), centerLocal);
      std::rotate(loop.begin(),
        at != loop.end() ? at : std::min_element(loop.begin(), loop.end()),
        loop.end());
      st = refined.mapOntoCircle(disk, sectorCount, cache);
      if (!st)
      {
        return Status::Error(where + " cannot be mapped: " + st.message());
      }
      for (int l : loop)
      {
        protectedVertex[disk.VertexOrigin[l]] = 1;
      }
      // The free edges whose gates lie on this sector's boundary.
      for (int e : cellEdges[b])
      {
        if (T.EdgeFeature[e] >= 0)
        {
          continue;
        }
        bool here = false;
        for (int l : loop)
        {
          here = here || disk.VertexOrigin[l] == gate[e];
        }
        if (!here)
        {
          continue;
        }
        const int side = T.Edges[e][0] == b ? 0 : 1;
        st = refined.traceChord(sectorCount, center, gate[e], protectedVertex, spoke[e][side]);
        if (!st)
        {
          return Status::Error(
            "cannot trace the path of " + edgeName(T, e) + " in " + where + ": " + st.message());
        }
      }
      ++sectorCount;
    }
  }

  // 4. Paths, patches and their parametrization.
  layout.EdgePaths.resize(ne);
  for (int e = 0; e < ne; ++e)
  {
    if (spoke[e][0].empty() || spoke[e][1].empty())
    {
      return Status::Error("the path of " + edgeName(T, e) + " was not traced");
    }
    auto& path = layout.EdgePaths[e];
    path = spoke[e][0];
    path.insert(path.end(), spoke[e][1].rbegin() + 1, spoke[e][1].rend());
  }
  EdgeSet pathEdges;
  std::vector<std::vector<int>> vertexPaths;
  if (Status st = pathIncidence(layout.EdgePaths, refined.vertexCount(), pathEdges, vertexPaths);
      !st)
  {
    return st;
  }
  std::map<int, int> centroidTriangle; // centroid vertex -> triangle of T
  for (size_t t = 0; t < T.Triangles.size(); ++t)
  {
    centroidTriangle[centroid[T.TriangleFace[t]]] = static_cast<int>(t);
  }
  std::vector<int> all(refined.faceCount());
  for (int f = 0; f < refined.faceCount(); ++f)
  {
    all[f] = f;
  }
  const auto cutByPaths = [&](int a, int b) { return pathEdges.contains(a, b); };
  const auto patches = refined.components(all, cutByPaths);
  if (patches.size() != T.Triangles.size())
  {
    return Status::Error("the paths cut the surface into " + std::to_string(patches.size()) +
      " pieces, T has " + std::to_string(T.Triangles.size()) + " triangles");
  }
  std::vector<int> patchOfTriangle(T.Triangles.size(), -1);
  std::vector<int> facePatch(refined.faceCount(), -1);
  for (size_t p = 0; p < patches.size(); ++p)
  {
    int triangle = -1, found = 0;
    for (int f : patches[p])
    {
      for (int v : refined.Faces[f])
      {
        const auto it = centroidTriangle.find(v);
        if (it != centroidTriangle.end() && it->second != triangle)
        {
          triangle = it->second;
          ++found;
        }
      }
    }
    if (found != 1 || patchOfTriangle[triangle] >= 0)
    {
      return Status::Error("a piece cut out by the paths (around face " +
        std::to_string(refined.Origin[patches[p][0]]) + ") holds " + std::to_string(found) +
        " meeting points of three cells, not one");
    }
    patchOfTriangle[triangle] = static_cast<int>(p);
    for (int f : patches[p])
    {
      facePatch[f] = triangle;
    }
  }
  refined.Region = facePatch; // from here on a face's region is its patch

  // Slivers of T along straight creases: flip their free edges.
  if (std::isfinite(flipAngle))
  {
    if (Status st = flipWideCorners(refined, T, layout.EdgePaths, flipAngle, layout.Flips); !st)
    {
      return st;
    }
  }
  if (layout.Flips > 0)
  {
    if (Status st = pathIncidence(layout.EdgePaths, refined.vertexCount(), pathEdges, vertexPaths);
        !st)
    {
      return st;
    }
  }

  // An interior edge joining two vertices of one side would be flattened onto that side: split it.
  const auto sameSide = [&](int a, int b)
  {
    const auto& pa = vertexPaths[a];
    const auto& pb = vertexPaths[b];
    return std::find_first_of(pa.begin(), pa.end(), pb.begin(), pb.end()) != pa.end();
  };
  for (int f = 0; f < refined.faceCount(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = refined.Faces[f][c], b = refined.Faces[f][(c + 1) % 3];
      if (!pathEdges.contains(a, b) && sameSide(a, b))
      {
        refined.splitEdge(a, b, 0.5);
        vertexPaths.emplace_back();
        c = -1; // face f changed: look at it again
      }
    }
  }

  layout.Positions = refined.Positions;
  layout.Faces = refined.Faces;
  layout.FaceOrigin = refined.Origin;
  layout.FacePatch = refined.Region;
  layout.PatchFaces.resize(refined.faceCount());
  layout.SmallestRelativeArea = 1.0;
  std::vector<std::vector<int>> patchFaces(T.Triangles.size());
  for (int f = 0; f < refined.faceCount(); ++f)
  {
    patchFaces[refined.Region[f]].push_back(f);
  }
  // Each patch cut out and bounded (in order: the mesh's face marks are shared), then mapped onto
  // its base triangle (on `parallel`: the maps are independent), then listed in order.
  const int patchCount = static_cast<int>(T.Triangles.size());
  std::vector<LocalDisk> disks(patchCount);
  std::vector<Eigen::MatrixX2d> boundaryUVs(patchCount), UVs(patchCount);
  std::vector<std::vector<Eigen::Vector3d>> positions(patchCount);
  const auto where = [](int t) { return "the patch of triangle " + std::to_string(t) + " of T"; };
  for (int t = 0; t < patchCount; ++t)
  {
    LocalDisk& disk = disks[t];
    Status st = refined.localDisk(patchFaces[t], cutByPaths, disk);
    if (!st)
    {
      return Status::Error(where(t) + " is not a disk: " + st.message());
    }
    // Its boundary must be the paths of the triangle's three edges, in order.
    auto& loop = disk.Boundary;
    const auto& corners = T.Triangles[t];
    const auto at = std::find_if(loop.begin(),
      loop.end(),
      [&](int l) { return disk.VertexOrigin[l] == T.Vertices[corners[0]].MeshVertex; });
    if (at == loop.end())
    {
      return Status::Error(where(t) + " does not reach its corner " + std::to_string(corners[0]));
    }
    std::rotate(loop.begin(), at, loop.end());
    Eigen::MatrixX2d& boundaryUV = boundaryUVs[t];
    boundaryUV.resize(static_cast<Eigen::Index>(loop.size()), 2);
    size_t k = 0;
    const Eigen::Vector2d cornerUV[3] = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.0, 1.0 } };
    for (int side = 0; side < 3; ++side)
    {
      const int a = corners[side], b = corners[(side + 1) % 3];
      const int e = T.findEdge(a, b);
      std::vector<int> path = layout.EdgePaths[e];
      if (T.Edges[e][0] != a)
      {
        std::reverse(path.begin(), path.end());
      }
      double length = 0.0;
      for (size_t i = 1; i < path.size(); ++i)
      {
        length += (refined.Positions[path[i]] - refined.Positions[path[i - 1]]).norm();
      }
      double along = 0.0;
      for (size_t i = 0; i + 1 < path.size(); ++i, ++k)
      {
        if (k >= loop.size() || disk.VertexOrigin[loop[k]] != path[i])
        {
          return Status::Error(where(t) + " is not bounded by the path of " + edgeName(T, e));
        }
        const double s = along / length;
        boundaryUV.row(static_cast<Eigen::Index>(k)) =
          ((1.0 - s) * cornerUV[side] + s * cornerUV[(side + 1) % 3]).transpose();
        along += (refined.Positions[path[i + 1]] - refined.Positions[path[i]]).norm();
      }
    }
    if (k != loop.size())
    {
      return Status::Error(where(t) + " has more boundary than its three paths");
    }
    positions[t] = refined.positionsOf(disk);
  }
  std::vector<Status> mapped(patchCount);
  parallelFor(parallel,
    patchCount,
    8,
    [&](int begin, int end)
    {
      for (int t = begin; t < end; ++t)
      {
        mapped[t] = meanValueParametrization(cache,
          positions[t],
          disks[t].Corners,
          disks[t].Boundary,
          boundaryUVs[t],
          UVs[t],
          EdgeWeights::MeanValue);
      }
    });
  std::vector<Eigen::RowVector3d> coordinates;
  for (int t = 0; t < patchCount; ++t)
  {
    if (!mapped[t])
    {
      return Status::Error(where(t) + " cannot be parametrized: " + mapped[t].message());
    }
    const LocalDisk& disk = disks[t];
    const Eigen::MatrixX2d& UV = UVs[t];
    const int offset = static_cast<int>(layout.PatchVertexOrigin.size());
    for (size_t l = 0; l < positions[t].size(); ++l)
    {
      layout.PatchVertexOrigin.push_back(disk.VertexOrigin[l]);
      coordinates.emplace_back(1.0 - UV(l, 0) - UV(l, 1), UV(l, 0), UV(l, 1));
    }
    for (size_t i = 0; i < disk.Faces.size(); ++i)
    {
      const auto& c = disk.Corners[i];
      const double area = 2.0 * 0.5 *
        cross2(
          (UV.row(c[1]) - UV.row(c[0])).transpose(), (UV.row(c[2]) - UV.row(c[0])).transpose());
      layout.InvertedFaceCount += area <= 0.0;
      layout.SmallestRelativeArea = std::min(layout.SmallestRelativeArea, area);
      layout.PatchFaces[disk.Faces[i]] = { offset + c[0], offset + c[1], offset + c[2] };
    }
  }
  layout.PatchVertexCoordinates.resize(static_cast<Eigen::Index>(coordinates.size()), 3);
  for (size_t v = 0; v < coordinates.size(); ++v)
  {
    layout.PatchVertexCoordinates.row(static_cast<Eigen::Index>(v)) = coordinates[v];
  }
  return Status();
}

} // namespace tqm
