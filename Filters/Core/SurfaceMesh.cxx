// Adjacency is built by sorting the 3F face sides by their vertex pair: O(F log F), no hashing, so
// the edge numbering depends only on the input.
#include "SurfaceMesh.h"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <tuple>

namespace tqm
{

namespace
{
struct FaceSide
{
  int Low, High, Face, Corner;
};
} // namespace

std::vector<Eigen::Vector3d> SurfaceMesh::vertexPositions() const
{
  std::vector<Eigen::Vector3d> list(this->vertexCount());
  for (int v = 0; v < this->vertexCount(); ++v)
  {
    list[v] = this->Positions.row(v).transpose();
  }
  return list;
}

Status SurfaceMesh::checkDistinctPositions(const Eigen::MatrixX3d& V)
{
  const int nv = static_cast<int>(V.rows());
  std::vector<int> byPosition(nv);
  std::iota(byPosition.begin(), byPosition.end(), 0);
  const auto position = [&V](int v) { return std::make_tuple(V(v, 0), V(v, 1), V(v, 2)); };
  std::sort(byPosition.begin(),
    byPosition.end(),
    [&](int a, int b)
    { return position(a) < position(b) || (position(a) == position(b) && a < b); });
  for (int k = 0; k + 1 < nv; ++k)
  {
    const int a = byPosition[k], b = byPosition[k + 1];
    if (position(a) == position(b))
    {
      std::ostringstream msg;
      msg << "vertices " << a << " and " << b << " are at the same position (" << V(a, 0) << ", "
          << V(a, 1) << ", " << V(a, 2)
          << "): the surface is torn there; merge coincident points first (vtkCleanPolyData)";
      return Status::Error(msg.str());
    }
  }
  return Status();
}

std::string SurfaceMesh::describeMisorientation() const
{
  if (this->MisorientedEdge < 0)
  {
    return std::string();
  }
  const auto& ends = this->Edges[this->MisorientedEdge];
  const auto& faces = this->EdgeFaceList[this->MisorientedEdge];
  std::ostringstream msg;
  msg << "triangles " << faces[0] << " and " << faces[1] << " run through their edge (" << ends[0]
      << ", " << ends[1] << ") the same way";
  return msg.str();
}

Status SurfaceMesh::checkManifoldVertices() const
{
  // A vertex's triangles, walked around it from one triangle to the next across its edges (each
  // edge has at most two), form one fan when the walk meets them all: the triangles at v are half
  // the edge-triangle incidences of its edges, each triangle having two edges at v.
  const auto otherEdgeAt = [this](int v, int f, int e)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int g = this->FaceEdgeList[f][c];
      if (g != e && (this->Edges[g][0] == v || this->Edges[g][1] == v))
      {
        return g;
      }
    }
    return -1;
  };
  for (int v = 0; v < this->vertexCount(); ++v)
  {
    const int degree = static_cast<int>(this->neighborsEnd(v) - this->neighborsBegin(v));
    int incidences = 0;
    for (int k = 0; k < degree; ++k)
    {
      incidences += this->EdgeFaceList[this->neighborEdge(v, k)][1] >= 0 ? 2 : 1;
    }
    const int start = this->neighborEdge(v, 0);
    int walked = 0;
    // Both ways from the first edge: the second way only when the first met a boundary edge.
    for (int side = 0; side < 2; ++side)
    {
      int e = start, f = this->EdgeFaceList[start][side];
      bool closed = false;
      while (f >= 0)
      {
        ++walked;
        e = otherEdgeAt(v, f, e);
        const auto& pair = this->EdgeFaceList[e];
        f = pair[0] == f ? pair[1] : pair[0];
        if (e == start)
        {
          closed = true; // back at the first edge: the fan closes
          break;
        }
      }
      if (closed)
      {
        break;
      }
    }
    if (2 * walked < incidences)
    {
      std::ostringstream msg;
      msg << "vertex " << v << " is not manifold: its " << incidences / 2
          << " triangles form more than one fan, meeting only there (sheets of surface touching at "
             "a point); give each fan a vertex of its own";
      return Status::Error(msg.str());
    }
  }
  return Status();
}

Status SurfaceMesh::build(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, SurfaceMesh& mesh)
{
  const int nv = static_cast<int>(V.rows());
  const int nf = static_cast<int>(F.rows());
  if (nf == 0)
  {
    return Status::Error("the mesh has no triangles");
  }
  for (int v = 0; v < nv; ++v)
  {
    if (!V.row(v).allFinite())
    {
      std::ostringstream msg;
      msg << "vertex " << v << " has a coordinate that is not a finite number";
      return Status::Error(msg.str());
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (F(f, c) < 0 || F(f, c) >= nv)
      {
        std::ostringstream msg;
        msg << "triangle " << f << " refers to vertex " << F(f, c) << ", but the mesh has " << nv
            << " vertices";
        return Status::Error(msg.str());
      }
    }
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 2) == F(f, 0))
    {
      std::ostringstream msg;
      msg << "triangle " << f << " is degenerate: it uses vertex "
          << (F(f, 0) == F(f, 1) || F(f, 0) == F(f, 2) ? F(f, 0) : F(f, 1)) << " twice";
      return Status::Error(msg.str());
    }
  }

  // Face sides ordered by (low vertex, high vertex, face, corner): a counting sort on the low
  // vertex, then a stable sort of each (small) bucket on the high one.
  std::vector<int> bucket(nv + 1, 0);
  for (int f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++bucket[std::min(F(f, c), F(f, (c + 1) % 3)) + 1];
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    bucket[v + 1] += bucket[v];
  }
  std::vector<FaceSide> sides(3 * static_cast<size_t>(nf));
  std::vector<int> next(bucket.begin(), bucket.end() - 1);
  for (int f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = F(f, c);
      const int b = F(f, (c + 1) % 3);
      sides[next[std::min(a, b)]++] = { std::min(a, b), std::max(a, b), f, c };
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    std::stable_sort(sides.begin() + bucket[v],
      sides.begin() + bucket[v + 1],
      [](const FaceSide& x, const FaceSide& y) { return x.High < y.High; });
  }

  SurfaceMesh result;
  result.Positions = V;
  result.Faces = F;
  result.FaceEdgeList.assign(nf, { -1, -1, -1 });
  for (size_t i = 0; i < sides.size();)
  {
    size_t j = i;
    while (j < sides.size() && sides[j].Low == sides[i].Low && sides[j].High == sides[i].High)
    {
      ++j;
    }
    if (j - i > 2)
    {
      std::ostringstream msg;
      msg << "non-manifold edge (" << sides[i].Low << ", " << sides[i].High << ") is shared by "
          << (j - i) << " triangles:";
      for (size_t k = i; k < j; ++k)
      {
        msg << ' ' << sides[k].Face;
      }
      return Status::Error(msg.str());
    }
    const int e = static_cast<int>(result.Edges.size());
    result.Edges.push_back({ sides[i].Low, sides[i].High });
    result.EdgeFaceList.push_back({ sides[i].Face, j - i == 2 ? sides[i + 1].Face : -1 });
    for (size_t k = i; k < j; ++k)
    {
      result.FaceEdgeList[sides[k].Face][sides[k].Corner] = e;
    }
    if (j - i == 2)
    {
      // Consistent orientation: the two faces traverse the edge in opposite directions.
      const auto& s0 = sides[i];
      const auto& s1 = sides[i + 1];
      if (F(s0.Face, s0.Corner) == F(s1.Face, s1.Corner) && result.MisorientedEdge < 0)
      {
        result.MisorientedEdge = e;
      }
    }
    i = j;
  }

  // Vertex neighbourhoods in compressed rows, neighbours sorted.
  std::vector<int> degree(nv, 0);
  for (const auto& e : result.Edges)
  {
    ++degree[e[0]];
    ++degree[e[1]];
  }
  for (int v = 0; v < nv; ++v)
  {
    if (degree[v] == 0)
    {
      std::ostringstream msg;
      msg << "vertex " << v << " is not used by any triangle (remove unreferenced points first)";
      return Status::Error(msg.str());
    }
  }
  result.NeighborOffsets.assign(nv + 1, 0);
  for (int v = 0; v < nv; ++v)
  {
    result.NeighborOffsets[v + 1] = result.NeighborOffsets[v] + degree[v];
  }
  result.Neighbors.resize(result.NeighborOffsets[nv]);
  result.NeighborEdges.resize(result.NeighborOffsets[nv]);
  std::vector<int> fill(result.NeighborOffsets.begin(), result.NeighborOffsets.end() - 1);
  std::vector<std::pair<int, int>> incident; // (neighbour, edge) of one vertex, to sort
  for (int e = 0; e < result.edgeCount(); ++e)
  {
    const auto& ev = result.Edges[e];
    result.Neighbors[fill[ev[0]]] = ev[1];
    result.NeighborEdges[fill[ev[0]]++] = e;
    result.Neighbors[fill[ev[1]]] = ev[0];
    result.NeighborEdges[fill[ev[1]]++] = e;
  }
  for (int v = 0; v < nv; ++v)
  {
    const int b = result.NeighborOffsets[v];
    const int n = degree[v];
    incident.resize(n);
    for (int k = 0; k < n; ++k)
    {
      incident[k] = { result.Neighbors[b + k], result.NeighborEdges[b + k] };
    }
    std::sort(incident.begin(), incident.end());
    for (int k = 0; k < n; ++k)
    {
      result.Neighbors[b + k] = incident[k].first;
      result.NeighborEdges[b + k] = incident[k].second;
    }
  }

  result.buildBoundaryLoops();
  result.buildComponents();
  mesh = std::move(result);
  return Status();
}

int SurfaceMesh::findEdge(int a, int b) const
{
  const int* begin = this->neighborsBegin(a);
  const int* end = this->neighborsEnd(a);
  const int* it = std::lower_bound(begin, end, b);
  return (it != end && *it == b) ? this->neighborEdge(a, static_cast<int>(it - begin)) : -1;
}

void SurfaceMesh::buildBoundaryLoops()
{
  // Each loop starts along the direction of its first edge's face and walks boundary edges,
  // preferring at every vertex an edge whose face leaves from there (so loops follow the faces on
  // oriented meshes); on a mesh that is not oriented consistently it still closes, since every
  // vertex has an even number of boundary edges. Ties (loops touching at a vertex) go to the
  // smaller edge index.
  std::vector<std::vector<int>> incident(this->vertexCount());
  std::vector<int> from(this->edgeCount(), -1); // the vertex the edge's face leaves from
  for (int e = 0; e < this->edgeCount(); ++e)
  {
    if (!this->isBoundaryEdge(e))
    {
      continue;
    }
    const int f = this->EdgeFaceList[e][0];
    for (int c = 0; c < 3; ++c)
    {
      if (this->FaceEdgeList[f][c] == e)
      {
        from[e] = this->Faces(f, c);
      }
    }
    incident[this->Edges[e][0]].push_back(e);
    incident[this->Edges[e][1]].push_back(e);
  }
  std::vector<char> used(this->edgeCount(), 0);
  for (int e0 = 0; e0 < this->edgeCount(); ++e0)
  {
    if (from[e0] < 0 || used[e0])
    {
      continue;
    }
    std::vector<int> loop;
    int vertex = from[e0];
    for (int e = e0; e >= 0;)
    {
      used[e] = 1;
      loop.push_back(vertex);
      vertex = this->Edges[e][0] == vertex ? this->Edges[e][1] : this->Edges[e][0];
      int next = -1;
      for (int candidate : incident[vertex])
      {
        if (!used[candidate] && (next < 0 || (from[candidate] == vertex && from[next] != vertex)))
        {
          next = candidate;
        }
      }
      e = next;
    }
    this->Loops.push_back(std::move(loop));
  }
}

void SurfaceMesh::buildComponents()
{
  const int nv = this->vertexCount();
  this->Components.assign(nv, -1);
  this->ComponentCount = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < nv; ++seed)
  {
    if (this->Components[seed] >= 0)
    {
      continue;
    }
    const int id = this->ComponentCount++;
    this->Components[seed] = id;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      for (const int* n = this->neighborsBegin(v); n != this->neighborsEnd(v); ++n)
      {
        if (this->Components[*n] < 0)
        {
          this->Components[*n] = id;
          stack.push_back(*n);
        }
      }
    }
  }
}

double SurfaceMesh::boundingBoxDiagonal() const
{
  return (this->Positions.colwise().maxCoeff() - this->Positions.colwise().minCoeff()).norm();
}

} // namespace tqm
