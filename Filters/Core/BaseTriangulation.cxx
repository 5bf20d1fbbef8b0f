#include "BaseTriangulation.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace tqm
{

int BaseTriangulation::findEdge(int a, int b) const
{
  const std::array<int, 2> key{ std::min(a, b), std::max(a, b) };
  const auto it = std::lower_bound(this->Edges.begin(), this->Edges.end(), key);
  return (it != this->Edges.end() && *it == key) ? static_cast<int>(it - this->Edges.begin()) : -1;
}

namespace
{

std::string cellList(const std::vector<int>& cells)
{
  std::ostringstream s;
  for (size_t i = 0; i < cells.size(); ++i)
  {
    s << (i ? ", " : "") << cells[i];
  }
  return s.str();
}

/// The cells around a junction in the surface's orientation: the labels met walking the boundary of
/// its faces, with repeats removed. Empty when that boundary is not one simple loop.
std::vector<int> junctionPolygon(const SurfaceMesh& mesh,
  const std::vector<int>& faces,
  const std::vector<int>& label)
{
  const std::set<int> inside(faces.begin(), faces.end());
  std::map<int, int> next; // boundary half-edges, from -> to
  for (int f : faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      const auto& ef = mesh.edgeFaces(mesh.faceEdge(f, c));
      const int other = ef[0] == f ? ef[1] : ef[0];
      if (other >= 0 && inside.count(other))
      {
        continue;
      }
      if (!next.emplace(mesh.faces()(f, c), mesh.faces()(f, (c + 1) % 3)).second)
      {
        return {}; // pinched: two boundary half-edges leave one vertex
      }
    }
  }
  std::vector<int> loop;
  int v = next.begin()->first;
  for (size_t steps = 0; steps < next.size(); ++steps)
  {
    loop.push_back(v);
    const auto it = next.find(v);
    if (it == next.end())
    {
      return {};
    }
    v = it->second;
  }
  if (v != loop.front())
  {
    return {}; // more than one boundary loop (a junction with a hole)
  }
  std::vector<int> polygon;
  for (int u : loop)
  {
    if (polygon.empty() || polygon.back() != label[u])
    {
      polygon.push_back(label[u]);
    }
  }
  while (polygon.size() > 1 && polygon.back() == polygon.front())
  {
    polygon.pop_back();
  }
  std::vector<int> sorted(polygon);
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
  {
    return {}; // a cell met twice around the junction
  }
  // Start at the smallest cell, so equal junctions give equal polygons.
  std::rotate(polygon.begin(), std::min_element(polygon.begin(), polygon.end()), polygon.end());
  return polygon;
}

/// Splits a k-gon of cells into k - 2 triangles from one corner, choosing a corner whose diagonals
/// join cells that do not meet elsewhere (else the diagonal would be an edge of T twice). False if
/// none does.
bool fanSplit(const std::vector<int>& polygon,
  const std::set<std::pair<int, int>>& adjacent,
  std::vector<std::array<int, 3>>& triangles)
{
  const int k = static_cast<int>(polygon.size());
  for (int r = 0; r < k; ++r)
  {
    bool clear = true;
    for (int j = 2; j < k - 1 && clear; ++j)
    {
      const int a = polygon[r], b = polygon[(r + j) % k];
      clear = !adjacent.count(std::minmax(a, b));
    }
    if (clear)
    {
      for (int i = 1; i + 1 < k; ++i)
      {
        triangles.push_back({ polygon[r], polygon[(r + i) % k], polygon[(r + i + 1) % k] });
      }
      return true;
    }
  }
  return false;
}

/// Is the link of every vertex one fan (a cycle inside, a path on the boundary)? Reports those that
/// are not.
void checkVertexFans(const BaseTriangulation& T, std::vector<BaseTriangulationProblem>& problems)
{
  std::vector<std::map<int, int>> link(
    T.Vertices.size()); // vertex -> (u -> w) per triangle (v, u, w)
  std::vector<char> broken(T.Vertices.size(), 0);
  for (const auto& t : T.Triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (!link[t[c]].emplace(t[(c + 1) % 3], t[(c + 2) % 3]).second)
      {
        broken[t[c]] = 1;
      }
    }
  }
  for (size_t v = 0; v < link.size(); ++v)
  {
    const auto& l = link[v];
    if (l.empty())
    {
      problems.push_back({ { static_cast<int>(v) },
        {},
        "base vertex " + std::to_string(v) + " belongs to no triangle of T" });
      continue;
    }
    std::set<int> targets;
    for (const auto& [u, w] : l)
    {
      targets.insert(w);
    }
    int start = l.begin()->first, starts = 0;
    for (const auto& [u, w] : l)
    {
      if (!targets.count(u))
      {
        start = u;
        ++starts;
      }
    }
    // Walk the link from its start: one cycle (inside) or one path (on the boundary) uses every
    // edge.
    int u = start;
    size_t steps = 0;
    for (auto it = l.find(u); it != l.end() && steps < l.size(); it = l.find(u))
    {
      u = it->second;
      ++steps;
      if (u == start)
      {
        break;
      }
    }
    const bool fan = steps == l.size() && (starts == 0 ? u == start : starts == 1);
    if (broken[v] || !fan)
    {
      problems.push_back({ { static_cast<int>(v) },
        {},
        "the triangles around base vertex " + std::to_string(v) + " do not form one fan" });
    }
  }
}

} // namespace

void extractBaseTriangulation(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const BaseVertexLabeling& labeling,
  BaseTriangulation& T,
  std::vector<BaseTriangulationProblem>& problems)
{
  T = BaseTriangulation();
  problems.clear();
  T.Vertices = labeling.Vertices;
  const int nb = static_cast<int>(T.Vertices.size());
  DecompositionTopology topology;
  decompositionTopology(mesh, labeling.Label, nb, topology);

  // The closed-ball property of the cells.
  for (int b = 0; b < nb; ++b)
  {
    const CellTopology& cell = topology.Cells[b];
    if (!cell.isDisk())
    {
      std::ostringstream s;
      s << "the cell of base vertex " << b << " (mesh vertex " << T.Vertices[b].MeshVertex
        << ") is not a disk: " << cell.ComponentCount << " component(s), Euler characteristic "
        << cell.EulerCharacteristic;
      problems.push_back({ { b }, {}, s.str(), true });
    }
  }
  std::set<std::pair<int, int>> adjacent;
  for (const Interface& i : topology.Interfaces)
  {
    adjacent.emplace(i.CellA, i.CellB);
    if (i.PieceCount > 1)
    {
      std::ostringstream s;
      s << "the cells of base vertices " << i.CellA << " and " << i.CellB << " meet along "
        << i.PieceCount << " separate interfaces";
      problems.push_back({ { i.CellA, i.CellB }, {}, s.str(), true });
    }
  }

  // Triangles from junctions. A junction seen twice (same polygon, touching at a vertex) is one.
  std::map<std::vector<int>, std::vector<int>> seen; // polygon -> vertices of its junctions
  for (size_t j = 0; j < topology.Junctions.size(); ++j)
  {
    const Junction& junction = topology.Junctions[j];
    const std::vector<int> polygon = junctionPolygon(mesh, junction.Faces, labeling.Label);
    if (polygon.size() < 3)
    {
      problems.push_back({ junction.Labels,
        junction.Faces,
        "the junction of cells " + cellList(junction.Labels) + " (triangle " +
          std::to_string(junction.Faces[0]) + ") is not a disk meeting each of them once",
        true });
      continue;
    }
    std::vector<int> corners;
    for (int f : junction.Faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        corners.push_back(mesh.faces()(f, c));
      }
    }
    std::sort(corners.begin(), corners.end());
    auto& earlier = seen[polygon];
    std::vector<int> common;
    std::set_intersection(
      earlier.begin(), earlier.end(), corners.begin(), corners.end(), std::back_inserter(common));
    const bool duplicate = !earlier.empty() && !common.empty();
    std::vector<int> merged;
    std::set_union(
      earlier.begin(), earlier.end(), corners.begin(), corners.end(), std::back_inserter(merged));
    earlier.swap(merged);
    if (duplicate)
    {
      continue;
    }
    if (!fanSplit(polygon, adjacent, T.Triangles))
    {
      problems.push_back({ polygon,
        junction.Faces,
        "the junction of cells " + cellList(polygon) + " cannot be split into triangles",
        true });
      continue;
    }
    T.TriangleJunction.resize(T.Triangles.size(), static_cast<int>(j));
  }

  // Edges, with how often and in which directions triangles use them.
  std::map<std::array<int, 2>, std::array<int, 2>> uses; // edge -> (forward, backward) counts
  for (const auto& t : T.Triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = t[c], b = t[(c + 1) % 3];
      ++uses[{ std::min(a, b), std::max(a, b) }][a < b ? 0 : 1];
    }
  }
  for (const auto& entry : uses)
  {
    T.Edges.push_back(entry.first);
  }
  T.EdgeFeature.assign(T.Edges.size(), -1);
  T.EdgeOnBoundary.assign(T.Edges.size(), 0);

  // Curve segments must be edges, each its own.
  for (int i = 0; i < features.size(); ++i)
  {
    if (features.Features[i].Kind == FeatureKind::Site)
    {
      continue;
    }
    const auto& ends = labeling.FeatureEnds[i];
    const int e = T.findEdge(ends[0], ends[1]);
    if (e < 0)
    {
      problems.push_back({ { ends[0], ends[1] },
        {},
        features.describe(i) + " is not an edge of T: the cells of its ends " +
          std::to_string(ends[0]) + " and " + std::to_string(ends[1]) + " share no junction" });
    }
    else if (T.EdgeFeature[e] >= 0)
    {
      problems.push_back({ { ends[0], ends[1] },
        {},
        features.describe(T.EdgeFeature[e]) + " and " + features.describe(i) +
          " join the same base vertices " + std::to_string(ends[0]) + " and " +
          std::to_string(ends[1]) });
    }
    else
    {
      T.EdgeFeature[e] = i;
      T.EdgeOnBoundary[e] = features.Features[i].Kind == FeatureKind::Boundary;
    }
  }

  // Every edge has two triangles in opposite directions, or one on the boundary.
  for (size_t e = 0; e < T.Edges.size(); ++e)
  {
    const auto& count = uses[T.Edges[e]];
    const int a = T.Edges[e][0], b = T.Edges[e][1];
    const bool ok =
      T.EdgeOnBoundary[e] ? count[0] + count[1] == 1 : (count[0] == 1 && count[1] == 1);
    if (!ok)
    {
      std::ostringstream s;
      s << "edge (" << a << ", " << b << ") of T has " << count[0] + count[1] << " triangle(s)"
        << (count[0] + count[1] == 2 ? " with the same direction" : "");
      problems.push_back({ { a, b }, {}, s.str() });
    }
  }
  checkVertexFans(T, problems);
  if (problems.empty() && T.eulerCharacteristic() != mesh.eulerCharacteristic())
  {
    problems.push_back({ {},
      {},
      "T has Euler characteristic " + std::to_string(T.eulerCharacteristic()) + ", the surface " +
        std::to_string(mesh.eulerCharacteristic()) });
  }
}

} // namespace tqm
