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
  for (const Interface& i : topology.Interfaces)
  {
    if (i.PieceCount > 1)
    {
      std::ostringstream s;
      s << "the cells of base vertices " << i.CellA << " and " << i.CellB << " meet along "
        << i.PieceCount << " separate interfaces";
      // Insert where they meet the least: on the smallest piece.
      std::vector<int> faces;
      for (int e : i.SmallestPiece)
      {
        for (int f : mesh.edgeFaces(e))
        {
          if (f >= 0)
          {
            faces.push_back(f);
          }
        }
      }
      std::sort(faces.begin(), faces.end());
      faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
      problems.push_back({ { i.CellA, i.CellB }, faces, s.str(), true });
    }
  }

  // One triangle per face whose corners carry three labels: the point where the three cells meet
  // when every face is split into the pieces around its corners (see the header).
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    if (topology.FaceLabelCount[f] == 3)
    {
      const auto& F = mesh.faces();
      const auto& L = labeling.Label;
      T.Triangles.push_back({ L[F(f, 0)], L[F(f, 1)], L[F(f, 2)] });
      T.TriangleFace.push_back(f);
    }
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
