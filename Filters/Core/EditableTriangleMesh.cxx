#include "EditableTriangleMesh.h"

#include "MeanValueCache.h"

#include <algorithm>
#include <numeric>

namespace tqm
{

int EditableTriangleMesh::addVertex(const Eigen::Vector3d& position)
{
  this->Positions.push_back(position);
  // Room for a regular vertex's six faces at once, not grown a face at a time (a layout adds
  // faces to every vertex of the surface).
  this->VertexFaces.emplace_back().reserve(6);
  return this->vertexCount() - 1;
}

int EditableTriangleMesh::addFace(const std::array<int, 3>& corners, int region, int origin)
{
  const int f = this->faceCount();
  this->Faces.push_back(corners);
  this->UV.push_back({ Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero() });
  this->Region.push_back(region);
  this->Sector.push_back(-1);
  this->Origin.push_back(origin);
  this->Neighbors.push_back({ -1, -1, -1 });
  for (int v : corners)
  {
    this->VertexFaces[v].push_back(f);
  }
  this->link(f);
  return f;
}

int EditableTriangleMesh::corner(int f, int v) const
{
  const auto& c = this->Faces[f];
  return c[0] == v ? 0 : c[1] == v ? 1 : c[2] == v ? 2 : -1;
}

int EditableTriangleMesh::across(int f, int a, int b) const
{
  const auto& c = this->Faces[f];
  const int ca = this->corner(f, a);
  if (ca >= 0 && c[(ca + 1) % 3] == b)
  {
    return this->Neighbors[f][ca];
  }
  if (ca >= 0 && c[(ca + 2) % 3] == b)
  {
    return this->Neighbors[f][(ca + 2) % 3];
  }
  return this->searchAcross(f, a, b);
}

void EditableTriangleMesh::link(int f)
{
  for (int c = 0; c < 3; ++c)
  {
    const int a = this->Faces[f][c], b = this->Faces[f][(c + 1) % 3];
    const int g = this->searchAcross(f, a, b);
    this->Neighbors[f][c] = g;
    if (g >= 0)
    {
      const int ga = this->corner(g, a);
      this->Neighbors[g][this->Faces[g][(ga + 1) % 3] == b ? ga : (ga + 2) % 3] = f;
    }
  }
}

int EditableTriangleMesh::searchAcross(int f, int a, int b) const
{
  for (int g : this->VertexFaces[a])
  {
    if (g != f && this->corner(g, b) >= 0)
    {
      return g;
    }
  }
  return -1;
}

int EditableTriangleMesh::splitEdge(int q, int r, double t)
{
  const int w = this->addVertex(this->Positions[q] + t * (this->Positions[r] - this->Positions[q]));
  std::vector<int> faces;
  for (int f : this->VertexFaces[q])
  {
    if (this->corner(f, r) >= 0)
    {
      faces.push_back(f);
    }
  }
  std::vector<int> pieces;
  for (int f : faces)
  {
    // Corners x -> y along the edge in the face's direction, z opposite.
    const int cq = this->corner(f, q), cr = this->corner(f, r);
    const int cx = (cq + 1) % 3 == cr ? cq : cr;
    const int x = this->Faces[f][cx], y = this->Faces[f][(cx + 1) % 3];
    const int z = this->Faces[f][(cx + 2) % 3];
    const double s = x == q ? t : 1.0 - t;
    const Eigen::Vector2d uvx = this->UV[f][cx], uvy = this->UV[f][(cx + 1) % 3];
    const Eigen::Vector2d uvz = this->UV[f][(cx + 2) % 3], uvw = uvx + s * (uvy - uvx);

    const int g = this->addFace({ w, y, z }, this->Region[f], this->Origin[f]);
    this->Sector[g] = this->Sector[f];
    this->UV[g] = { uvw, uvy, uvz };
    this->Faces[f] = { x, w, z };
    this->UV[f] = { uvx, uvw, uvz };
    auto& yf = this->VertexFaces[y];
    yf.erase(std::find(yf.begin(), yf.end(), f));
    this->VertexFaces[w].push_back(f);
    pieces.push_back(f);
    pieces.push_back(g);
  }
  // addFace linked the new faces while the split faces still had their old corners.
  for (int f : pieces)
  {
    this->link(f);
  }
  return w;
}

Status EditableTriangleMesh::traceChord(int sector,
  int from,
  int to,
  std::vector<char>& protectedVertex,
  std::vector<int>& path)
{
  const auto faceOf = [this, sector](int v)
  {
    for (int f : this->vertexFaces(v))
    {
      if (this->Sector[f] == sector)
      {
        return f;
      }
    }
    return -1;
  };
  const int targetFace = faceOf(to);
  if (targetFace < 0)
  {
    return Status::Error("the chord's end is not in the sector");
  }
  const Eigen::Vector2d target = this->uv(targetFace, to);
  path.push_back(from);
  const int limit = 4 * this->faceCount() + 16;
  for (int p = from, step = 0; p != to; ++step)
  {
    if (step > limit)
    {
      return Status::Error("the chord does not reach its end");
    }
    int best = -1;
    double bestScore = -1e300;
    bool adjacent = false;
    for (int f : this->vertexFaces(p))
    {
      if (this->Sector[f] != sector)
      {
        continue;
      }
      const int c = this->corner(f, p);
      const int q = this->Faces[f][(c + 1) % 3], r = this->Faces[f][(c + 2) % 3];
      if (q == to || r == to)
      {
        adjacent = true;
        break;
      }
      const Eigen::Vector2d d = target - this->UV[f][c];
      const Eigen::Vector2d e1 = this->UV[f][(c + 1) % 3] - this->UV[f][c];
      const Eigen::Vector2d e2 = this->UV[f][(c + 2) % 3] - this->UV[f][c];
      const double score =
        std::min(cross2(e1, d) / (e1.norm() + 1e-300), cross2(d, e2) / (e2.norm() + 1e-300));
      if (score > bestScore)
      {
        bestScore = score;
        best = f;
      }
    }
    if (adjacent)
    {
      path.push_back(to);
      break;
    }
    if (best < 0)
    {
      return Status::Error("the chord reached a vertex outside its sector");
    }
    const int c = this->corner(best, p);
    const int q = this->Faces[best][(c + 1) % 3], r = this->Faces[best][(c + 2) % 3];
    const Eigen::Vector2d P = this->UV[best][c], Q = this->UV[best][(c + 1) % 3];
    const Eigen::Vector2d R = this->UV[best][(c + 2) % 3], d = target - P;
    const double denominator = cross2(R - Q, d);
    double t = std::abs(denominator) > 1e-300 ? cross2(P - Q, d) / denominator : 0.5;
    t = std::clamp(t, 0.0, 1.0);
    const int g = this->across(best, q, r);
    constexpr double snap = 1e-6;
    if (t < snap && !protectedVertex[q])
    {
      p = q;
    }
    else if (t > 1.0 - snap && !protectedVertex[r])
    {
      p = r;
    }
    else if (g < 0 || this->Sector[g] != sector)
    {
      return Status::Error("the chord leaves its sector between vertices " + std::to_string(q) +
        " and " + std::to_string(r));
    }
    else
    {
      p = this->splitEdge(q, r, std::clamp(t, 1e-9, 1.0 - 1e-9));
      protectedVertex.push_back(0);
    }
    protectedVertex[p] = 1;
    path.push_back(p);
  }
  for (int v : path)
  {
    protectedVertex[v] = 1;
  }
  return Status();
}

std::vector<Eigen::Vector3d> EditableTriangleMesh::positionsOf(const LocalDisk& disk) const
{
  std::vector<Eigen::Vector3d> P(disk.VertexOrigin.size());
  for (size_t l = 0; l < P.size(); ++l)
  {
    P[l] = this->Positions[disk.VertexOrigin[l]];
  }
  return P;
}

Status EditableTriangleMesh::mapOntoCircle(const LocalDisk& disk, int sector, MeanValueCache* cache)
{
  const std::vector<Eigen::Vector3d> P = this->positionsOf(disk);
  Eigen::MatrixX2d UV;
  if (Status st = meanValueParametrization(cache,
        P,
        disk.Corners,
        disk.Boundary,
        circleByArcLength(P, disk.Boundary),
        UV,
        EdgeWeights::SymmetrizedMeanValue);
      !st)
  {
    return st;
  }
  for (size_t i = 0; i < disk.Faces.size(); ++i)
  {
    this->Sector[disk.Faces[i]] = sector;
    for (int c = 0; c < 3; ++c)
    {
      this->UV[disk.Faces[i]][c] = UV.row(disk.Corners[i][c]).transpose();
    }
  }
  return Status();
}

std::vector<std::vector<int>> EditableTriangleMesh::components(const std::vector<int>& faces,
  const std::function<bool(int, int)>& separated) const
{
  // piece[f]: -2 outside the set, -1 in it and not reached yet, else its component.
  std::vector<int>& piece = this->markFaces(faces);
  std::vector<std::vector<int>> result;
  for (int seed : faces)
  {
    if (piece[seed] >= 0)
    {
      continue;
    }
    const int id = static_cast<int>(result.size());
    result.emplace_back();
    std::vector<int> stack{ seed };
    piece[seed] = id;
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      result[id].push_back(f);
      for (int c = 0; c < 3; ++c)
      {
        const int a = this->Faces[f][c], b = this->Faces[f][(c + 1) % 3];
        const int g = this->across(f, a, b);
        if (g >= 0 && piece[g] == -1 && !separated(a, b))
        {
          piece[g] = id;
          stack.push_back(g);
        }
      }
    }
    std::sort(result[id].begin(), result[id].end());
  }
  this->unmarkFaces(faces);
  return result;
}

Status EditableTriangleMesh::localDisk(const std::vector<int>& faces,
  const std::function<bool(int, int)>& separated,
  LocalDisk& disk) const
{
  disk = LocalDisk();
  disk.Faces = faces;
  std::vector<int>& index = this->markFaces(faces); // mesh face -> position in faces, or -2
  for (size_t i = 0; i < faces.size(); ++i)
  {
    index[faces[i]] = static_cast<int>(i);
  }
  // Union-find over corners: corners at one vertex of two joined faces are the same local vertex.
  std::vector<int> parent(3 * faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&parent](int x)
  {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]]; // path halving
    }
    return x;
  };
  std::vector<char> open(3 * faces.size(), 0); // the edge at this corner is on the boundary
  for (size_t i = 0; i < faces.size(); ++i)
  {
    const int f = faces[i];
    for (int c = 0; c < 3; ++c)
    {
      const int a = this->Faces[f][c], b = this->Faces[f][(c + 1) % 3];
      const int g = this->across(f, a, b);
      if (g < 0 || index[g] < 0 || separated(a, b))
      {
        open[3 * i + c] = 1;
        continue;
      }
      const int j = index[g];
      parent[root(3 * static_cast<int>(i) + c)] = root(3 * j + this->corner(g, a));
      parent[root(3 * static_cast<int>(i) + (c + 1) % 3)] = root(3 * j + this->corner(g, b));
    }
  }
  this->unmarkFaces(faces);
  std::vector<int> local(
    3 * faces.size(), -1); // root corner -> local vertex, in order of first use
  disk.Corners.resize(faces.size());
  for (size_t i = 0; i < faces.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      int& l = local[root(3 * static_cast<int>(i) + c)];
      if (l < 0)
      {
        l = static_cast<int>(disk.VertexOrigin.size());
        disk.VertexOrigin.push_back(this->Faces[faces[i]][c]);
      }
      disk.Corners[i][c] = l;
    }
  }
  const int V = static_cast<int>(disk.VertexOrigin.size()), F = static_cast<int>(faces.size());
  std::vector<int> next(V, -1); // per local vertex: the next one along its boundary half-edge
  int openEdges = 0, first = V;
  for (size_t i = 0; i < faces.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (open[3 * i + c])
      {
        ++openEdges;
        const int from = disk.Corners[i][c];
        if (next[from] >= 0)
        {
          return Status::Error(
            "it is pinched at vertex " + std::to_string(disk.VertexOrigin[from]));
        }
        next[from] = disk.Corners[i][(c + 1) % 3];
        first = std::min(first, from);
      }
    }
  }
  const size_t boundaryEdges = static_cast<size_t>(openEdges);
  const int E = (3 * F + openEdges) / 2;
  if (openEdges == 0 || V - E + F != 1)
  {
    return Status::Error("it is not a disk (Euler characteristic " + std::to_string(V - E + F) +
      ", " + std::to_string(openEdges) + " boundary edges)");
  }
  int v = first;
  do
  {
    disk.Boundary.push_back(v);
    if (next[v] < 0)
    {
      return Status::Error("its boundary is not closed");
    }
    v = next[v];
  } while (v != disk.Boundary.front() && disk.Boundary.size() <= boundaryEdges);
  if (disk.Boundary.size() != boundaryEdges)
  {
    return Status::Error("it has " +
      std::string(disk.Boundary.size() < boundaryEdges ? "more than one" : "a self-touching") +
      " boundary loop");
  }
  return Status();
}

std::vector<int>& EditableTriangleMesh::markFaces(const std::vector<int>& faces) const
{
  this->FaceMark.resize(this->Faces.size(), -2);
  for (int f : faces)
  {
    this->FaceMark[f] = -1;
  }
  return this->FaceMark;
}

void EditableTriangleMesh::unmarkFaces(const std::vector<int>& faces) const
{
  for (int f : faces)
  {
    this->FaceMark[f] = -2;
  }
}

} // namespace tqm
