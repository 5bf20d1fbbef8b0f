#include "DecompositionTopology.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace tqm
{

namespace
{
/// Union-find with path halving; the root of a set is its smallest element, so results are
/// deterministic.
class DisjointSets
{
public:
  explicit DisjointSets(int n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  int find(int x)
  {
    while (this->Parent[x] != x)
    {
      x = this->Parent[x] = this->Parent[this->Parent[x]];
    }
    return x;
  }
  void unite(int a, int b)
  {
    a = this->find(a);
    b = this->find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }

private:
  std::vector<int> Parent;
};
} // namespace

int DecompositionTopology::nonDiskCellCount() const
{
  return static_cast<int>(std::count_if(
    this->Cells.begin(), this->Cells.end(), [](const CellTopology& c) { return !c.isDisk(); }));
}

int DecompositionTopology::nonTriangularJunctionCount() const
{
  return static_cast<int>(std::count_if(this->Junctions.begin(),
    this->Junctions.end(),
    [](const Junction& j) { return j.Labels.size() != 3; }));
}

int DecompositionTopology::repeatedInterfaceCount() const
{
  return static_cast<int>(std::count_if(this->Interfaces.begin(),
    this->Interfaces.end(),
    [](const Interface& i) { return i.PieceCount > 1; }));
}

void decompositionTopology(const SurfaceMesh& mesh,
  const std::vector<int>& labels,
  int cellCount,
  DecompositionTopology& topology)
{
  const int nv = mesh.vertexCount();
  const int nf = mesh.faceCount();
  const int ne = mesh.edgeCount();
  const Eigen::MatrixX3i& F = mesh.faces();
  topology = DecompositionTopology();
  topology.Cells.assign(cellCount, CellTopology());

  // Cells: Euler characteristic and components of each label's subcomplex.
  DisjointSets cellParts(nv);
  for (int v = 0; v < nv; ++v)
  {
    ++topology.Cells[labels[v]].VertexCount;
    ++topology.Cells[labels[v]].EulerCharacteristic;
  }
  for (int e = 0; e < ne; ++e)
  {
    const auto& ev = mesh.edgeVertices(e);
    if (labels[ev[0]] == labels[ev[1]])
    {
      --topology.Cells[labels[ev[0]]].EulerCharacteristic;
      cellParts.unite(ev[0], ev[1]);
    }
  }
  topology.FaceLabelCount.assign(nf, 1);
  for (int f = 0; f < nf; ++f)
  {
    const int a = labels[F(f, 0)], b = labels[F(f, 1)], c = labels[F(f, 2)];
    if (a == b && b == c)
    {
      ++topology.Cells[a].EulerCharacteristic;
    }
    else
    {
      topology.FaceLabelCount[f] = (a == b || b == c || a == c) ? 2 : 3;
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    if (cellParts.find(v) == v)
    {
      ++topology.Cells[labels[v]].ComponentCount;
    }
  }

  // Junctions: 3-label faces, clustered across shared edges.
  DisjointSets junctionParts(nf);
  for (int e = 0; e < ne; ++e)
  {
    const auto& ef = mesh.edgeFaces(e);
    if (ef[1] >= 0 && topology.FaceLabelCount[ef[0]] == 3 && topology.FaceLabelCount[ef[1]] == 3)
    {
      junctionParts.unite(ef[0], ef[1]);
    }
  }
  topology.FaceJunction.assign(nf, -1);
  std::vector<int> rootJunction(nf, -1);
  for (int f = 0; f < nf; ++f)
  {
    if (topology.FaceLabelCount[f] < 3)
    {
      continue;
    }
    const int root = junctionParts.find(f);
    if (rootJunction[root] < 0)
    {
      rootJunction[root] = static_cast<int>(topology.Junctions.size());
      topology.Junctions.emplace_back();
    }
    Junction& j = topology.Junctions[rootJunction[root]];
    topology.FaceJunction[f] = rootJunction[root];
    j.Faces.push_back(f);
    for (int c = 0; c < 3; ++c)
    {
      j.Labels.push_back(labels[F(f, c)]);
    }
  }
  for (Junction& j : topology.Junctions)
  {
    std::sort(j.Labels.begin(), j.Labels.end());
    j.Labels.erase(std::unique(j.Labels.begin(), j.Labels.end()), j.Labels.end());
  }

  // Interfaces: edges joining two labels, in pieces connected through shared faces.
  std::vector<int> interfaceEdge(ne, -1); // edge -> dense index
  std::vector<int> edges;
  for (int e = 0; e < ne; ++e)
  {
    const auto& ev = mesh.edgeVertices(e);
    if (labels[ev[0]] != labels[ev[1]])
    {
      interfaceEdge[e] = static_cast<int>(edges.size());
      edges.push_back(e);
    }
  }
  DisjointSets pieces(static_cast<int>(edges.size()));
  for (int f = 0; f < nf; ++f)
  {
    if (topology.FaceLabelCount[f] == 1)
    {
      continue; // inside a cell: no interface edge
    }
    for (int c = 0; c < 3; ++c)
    {
      const int e0 = mesh.faceEdge(f, c);
      const int e1 = mesh.faceEdge(f, (c + 1) % 3);
      if (interfaceEdge[e0] < 0 || interfaceEdge[e1] < 0)
      {
        continue;
      }
      const auto& a = mesh.edgeVertices(e0);
      const auto& b = mesh.edgeVertices(e1);
      auto pair = [&](const std::array<int, 2>& ev)
      { return std::minmax(labels[ev[0]], labels[ev[1]]); };
      if (pair(a) == pair(b))
      {
        pieces.unite(interfaceEdge[e0], interfaceEdge[e1]);
      }
    }
  }
  std::map<std::pair<int, int>, Interface> byPair;
  for (size_t i = 0; i < edges.size(); ++i)
  {
    const auto& ev = mesh.edgeVertices(edges[i]);
    const auto key = std::minmax(labels[ev[0]], labels[ev[1]]);
    Interface& item = byPair[key];
    item.CellA = key.first;
    item.CellB = key.second;
    ++item.EdgeCount;
    if (pieces.find(static_cast<int>(i)) == static_cast<int>(i))
    {
      ++item.PieceCount;
    }
  }
  std::map<int, std::vector<int>> pieceEdges; // root -> edges, for pairs meeting more than once
  for (size_t i = 0; i < edges.size(); ++i)
  {
    const auto& ev = mesh.edgeVertices(edges[i]);
    if (byPair[std::minmax(labels[ev[0]], labels[ev[1]])].PieceCount > 1)
    {
      pieceEdges[pieces.find(static_cast<int>(i))].push_back(edges[i]);
    }
  }
  for (const auto& [root, list] : pieceEdges)
  {
    const auto& ev = mesh.edgeVertices(list.front());
    auto& smallest = byPair[std::minmax(labels[ev[0]], labels[ev[1]])].SmallestPiece;
    if (smallest.empty() || list.size() < smallest.size())
    {
      smallest = list;
    }
  }
  for (const auto& entry : byPair)
  {
    topology.Interfaces.push_back(entry.second);
  }
}

} // namespace tqm
