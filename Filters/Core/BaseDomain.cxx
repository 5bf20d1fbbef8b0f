#include "BaseDomain.h"

#include "CornerAngle.h"
#include "EdgeKey.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tqm
{

namespace
{
Eigen::Vector2d planar(const Eigen::Vector3d& w)
{
  return { w(1), w(2) };
}
} // namespace

int BaseDomain::findEdge(int a, int b) const
{
  const auto it = this->EdgeIndex.find(std::minmax(a, b));
  return it == this->EdgeIndex.end() ? -1 : it->second;
}

Status BaseDomain::prepare()
{
  const int nt = static_cast<int>(this->Triangles.size());
  this->EdgeIndex.clear();
  for (size_t e = 0; e < this->Edges.size(); ++e)
  {
    this->EdgeIndex[std::minmax(this->Edges[e][0], this->Edges[e][1])] = static_cast<int>(e);
  }
  this->Patches.assign(nt, PatchIndex());
  for (size_t f = 0; f < this->PatchFaces.size(); ++f)
  {
    const int t = this->PatchFaceTriangle[f];
    if (t < 0 || t >= nt)
    {
      return Status::Error("patch triangle " + std::to_string(f) + " names no triangle of T");
    }
    this->Patches[t].Faces.push_back(static_cast<int>(f));
  }
  this->Paths.assign(this->Edges.size(), {});
  this->PathLength.assign(this->Edges.size(), {});
  for (int t = 0; t < nt; ++t)
  {
    PatchIndex& patch = this->Patches[t];
    const std::string where = "the patch of triangle " + std::to_string(t) + " of T";
    if (patch.Faces.empty())
    {
      return Status::Error(where + " is empty");
    }
    // Buckets over the unit square holding the base triangle (about 4 faces a bucket).
    patch.Resolution = std::max(1, static_cast<int>(std::sqrt(patch.Faces.size() / 4.0)));
    const int r = patch.Resolution;
    patch.Buckets.assign(r * r, {});
    for (int f : patch.Faces)
    {
      Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
      for (int c : this->PatchFaces[f])
      {
        lo = lo.cwiseMin(planar(this->PatchCoordinates[c]));
        hi = hi.cwiseMax(planar(this->PatchCoordinates[c]));
      }
      const auto cell = [r](double x) { return std::clamp(static_cast<int>(x * r), 0, r - 1); };
      for (int j = cell(lo.y()); j <= cell(hi.y()); ++j)
      {
        for (int i = cell(lo.x()); i <= cell(hi.x()); ++i)
        {
          patch.Buckets[i + r * j].push_back(f);
        }
      }
    }
    // The boundary loop of the patch, in face direction, split at the corners into the sides.
    // An edge is on the boundary when one face uses it: count uses in a sorted list of keys.
    std::vector<std::uint64_t> uses;
    uses.reserve(3 * patch.Faces.size());
    for (int f : patch.Faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        uses.push_back(edgeKey(this->PatchFaces[f][c], this->PatchFaces[f][(c + 1) % 3]));
      }
    }
    std::sort(uses.begin(), uses.end());
    std::map<int, int> next;
    for (int f : patch.Faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int a = this->PatchFaces[f][c], b = this->PatchFaces[f][(c + 1) % 3];
        const auto [first, last] = std::equal_range(uses.begin(), uses.end(), edgeKey(a, b));
        if (last - first == 1 && !next.emplace(a, b).second)
        {
          return Status::Error(where + " is pinched");
        }
      }
    }
    const auto& corners = this->Triangles[t];
    for (int side = 0; side < 3; ++side)
    {
      // Walk from the point with weight 1 at corner `side` to the one at the next corner.
      int start = -1;
      for (const auto& [v, w] : next)
      {
        if (this->PatchCoordinates[v](side) > 1.0 - 1e-9)
        {
          start = v;
        }
      }
      const int e = this->findEdge(corners[side], corners[(side + 1) % 3]);
      if (start < 0 || e < 0)
      {
        return Status::Error(where + " lacks its corner " + std::to_string(corners[side]));
      }
      std::vector<Eigen::Vector3d> path{ this->PatchPoints[start] };
      int v = start;
      for (size_t steps = 0; steps <= next.size(); ++steps)
      {
        const auto it = next.find(v);
        if (it == next.end())
        {
          return Status::Error(where + " has an open boundary");
        }
        v = it->second;
        path.push_back(this->PatchPoints[v]);
        if (this->PatchCoordinates[v]((side + 1) % 3) > 1.0 - 1e-9)
        {
          break;
        }
      }
      if (corners[side] != this->Edges[e][0])
      {
        std::reverse(path.begin(), path.end());
      }
      if (this->Paths[e].empty())
      {
        this->Paths[e] = path;
        std::vector<double>& length = this->PathLength[e];
        length.assign(1, 0.0);
        for (size_t k = 1; k < path.size(); ++k)
        {
          length.push_back(length.back() + (path[k] - path[k - 1]).norm());
        }
      }
    }
  }
  return Status();
}

Eigen::Vector3d BaseDomain::edgePoint(int e, double s) const
{
  const std::vector<double>& length = this->PathLength[e];
  const std::vector<Eigen::Vector3d>& path = this->Paths[e];
  const double target = std::clamp(s, 0.0, 1.0) * length.back();
  const size_t k = std::min<size_t>(
    std::upper_bound(length.begin(), length.end(), target) - length.begin(), path.size() - 1);
  if (k == 0)
  {
    return path.front();
  }
  const double span = length[k] - length[k - 1];
  const double x = span > 0.0 ? (target - length[k - 1]) / span : 0.0;
  return (1.0 - x) * path[k - 1] + x * path[k];
}

Eigen::Vector3d BaseDomain::insidePoint(int t, const Eigen::Vector3d& w) const
{
  const PatchIndex& patch = this->Patches[t];
  const int r = patch.Resolution;
  const Eigen::Vector2d q = planar(w);
  const auto cell = [r](double x) { return std::clamp(static_cast<int>(x * r), 0, r - 1); };
  // The face whose barycentric coordinates of q are least negative: the one containing q, or the
  // nearest one should rounding put q just outside every face.
  int best = -1;
  double bestMin = -1e300;
  Eigen::Vector3d bestWeights = Eigen::Vector3d::Zero();
  const auto consider = [&](int f)
  {
    const auto& c = this->PatchFaces[f];
    const Eigen::Vector2d a = planar(this->PatchCoordinates[c[0]]);
    const Eigen::Vector2d b = planar(this->PatchCoordinates[c[1]]);
    const Eigen::Vector2d d = planar(this->PatchCoordinates[c[2]]);
    const double area = (b - a).x() * (d - a).y() - (b - a).y() * (d - a).x();
    if (!(std::abs(area) > 0.0))
    {
      return;
    }
    const double l1 = ((q - a).x() * (d - a).y() - (q - a).y() * (d - a).x()) / area;
    const double l2 = ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()) / area;
    const Eigen::Vector3d l(1.0 - l1 - l2, l1, l2);
    if (l.minCoeff() > bestMin)
    {
      bestMin = l.minCoeff();
      best = f;
      bestWeights = l;
    }
  };
  for (int f : patch.Buckets[cell(q.x()) + r * cell(q.y())])
  {
    consider(f);
  }
  if (bestMin < -1e-9)
  {
    for (int f : patch.Faces) // outside every face of its bucket: look at them all
    {
      consider(f);
    }
  }
  if (best < 0)
  {
    return this->PatchPoints[this->PatchFaces[patch.Faces.front()][0]]; // every face degenerate
  }
  const auto& c = this->PatchFaces[best];
  return bestWeights(0) * this->PatchPoints[c[0]] + bestWeights(1) * this->PatchPoints[c[1]] +
    bestWeights(2) * this->PatchPoints[c[2]];
}

std::vector<double> BaseDomain::edgeLengths() const
{
  std::vector<double> lengths;
  for (const std::vector<double>& along : this->PathLength)
  {
    lengths.push_back(along.back());
  }
  return lengths;
}

std::vector<std::array<double, 3>> BaseDomain::cornerAngles() const
{
  std::vector<std::array<double, 3>> angles(this->Triangles.size(), { 0.0, 0.0, 0.0 });
  for (size_t f = 0; f < this->PatchFaces.size(); ++f)
  {
    const auto& c = this->PatchFaces[f];
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (this->PatchCoordinates[c[j]](k) > 1.0 - 1e-9)
        {
          angles[this->PatchFaceTriangle[f]][k] += cornerAngle(this->PatchPoints[c[j]],
            this->PatchPoints[c[(j + 1) % 3]],
            this->PatchPoints[c[(j + 2) % 3]]);
        }
      }
    }
  }
  return angles;
}

Status baseDomainFromLayout(const SurfaceMesh& mesh,
  const BaseTriangulation& T,
  const PatchLayout& layout,
  BaseDomain& domain)
{
  domain = BaseDomain();
  for (const BaseVertex& b : T.Vertices)
  {
    domain.Vertices.push_back(mesh.positions().row(b.MeshVertex).transpose());
  }
  domain.Triangles = T.Triangles;
  domain.Edges = T.Edges;
  for (size_t e = 0; e < T.Edges.size(); ++e)
  {
    domain.EdgeCurve.push_back(T.EdgeOnBoundary[e] ? -2 : T.EdgeFeature[e]);
  }
  for (size_t v = 0; v < layout.PatchVertexOrigin.size(); ++v)
  {
    domain.PatchPoints.push_back(layout.Positions[layout.PatchVertexOrigin[v]]);
    domain.PatchCoordinates.push_back(layout.PatchVertexCoordinates.row(v).transpose());
  }
  domain.PatchFaces = layout.PatchFaces;
  domain.PatchFaceTriangle = layout.FacePatch;
  return domain.prepare();
}

} // namespace tqm
