#include "QuadDoublets.h"

#include "QuadCorners.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <optional>
#include <set>

namespace tqm
{

namespace
{
/// Drops the entries marked dead, keeping the order of the rest.
template<class T>
void dropDead(std::vector<T>& values, const std::vector<char>& dead)
{
  size_t kept = 0;
  for (size_t k = 0; k < values.size(); ++k)
  {
    if (!dead[k])
    {
      values[kept++] = values[k];
    }
  }
  values.resize(kept);
}

/// Drops the points and quads marked dead, and renumbers the quads' corners.
void compact(QuadMesh& mesh, const std::vector<char>& deadPoint, const std::vector<char>& deadQuad)
{
  std::vector<int> index(mesh.Points.size(), -1);
  for (size_t v = 0, kept = 0; v < mesh.Points.size(); ++v)
  {
    index[v] = deadPoint[v] ? -1 : static_cast<int>(kept++);
  }
  dropDead(mesh.Points, deadPoint);
  dropDead(mesh.PointCurve, deadPoint);
  dropDead(mesh.PointBaseVertex, deadPoint);
  dropDead(mesh.Quads, deadQuad);
  dropDead(mesh.QuadTriangle, deadQuad);
  dropDead(mesh.QuadTemplateType, deadQuad);
  dropDead(mesh.QuadTemplate, deadQuad);
  for (auto& quad : mesh.Quads)
  {
    for (int& v : quad)
    {
      v = index[v];
    }
  }
}

int cornerOf(const std::array<int, 4>& quad, int v)
{
  const auto it = std::find(quad.begin(), quad.end(), v);
  return it == quad.end() ? -1 : static_cast<int>(it - quad.begin());
}

/// The quad mesh being edited: per point its quads, kept up to date, and what is dropped.
class DoubletEditor
{
public:
  DoubletEditor(QuadMesh& mesh, const std::vector<char>& held)
    : Mesh(mesh)
    , Boundary(boundaryPoints(mesh))
    , Held(held)
    , PointQuads(mesh.Points.size())
    , DeadPoint(mesh.Points.size(), 0)
    , DeadQuad(mesh.Quads.size(), 0)
  {
    for (size_t q = 0; q < mesh.Quads.size(); ++q)
    {
      for (int v : mesh.Quads[q])
      {
        this->PointQuads[v].push_back(static_cast<int>(q));
      }
    }
  }

  /// An interior point with two quads that share both its edges: (v, a, b, c) and (v, c, d, a).
  /// Sets the two quads, the first's corners from v and the second's corner d.
  bool isDoublet(int v, int& q1, int& q2, std::array<int, 4>& s, int& d) const
  {
    if (this->Boundary[v] || this->PointQuads[v].size() != 2)
    {
      return false;
    }
    q1 = this->PointQuads[v][0];
    q2 = this->PointQuads[v][1];
    const auto& first = this->Mesh.Quads[q1];
    const auto& second = this->Mesh.Quads[q2];
    const int i = cornerOf(first, v), j = cornerOf(second, v);
    s = { v, first[(i + 1) % 4], first[(i + 2) % 4], first[(i + 3) % 4] };
    d = second[(j + 2) % 4];
    return second[(j + 1) % 4] == s[3] && second[(j + 3) % 4] == s[1] && d != s[2];
  }

  bool held(int v) const { return static_cast<size_t>(v) < this->Held.size() && this->Held[v]; }

  /// Merges every doublet whose point is not held, in order of the points' indices (a merge may
  /// make the two points across doublets in turn).
  int mergeFree()
  {
    std::set<int> candidates;
    for (int v = 0; v < static_cast<int>(this->PointQuads.size()); ++v)
    {
      candidates.insert(v);
    }
    int merged = 0;
    while (!candidates.empty())
    {
      const int v = *candidates.begin();
      candidates.erase(candidates.begin());
      int q1, q2, d;
      std::array<int, 4> s;
      if (this->held(v) || !this->isDoublet(v, q1, q2, s, d))
      {
        continue;
      }
      const int a = s[1], c = s[3];
      this->replace(q1, std::array<int, 4>{ a, s[2], c, d });
      this->replace(q2, std::nullopt);
      this->DeadPoint[v] = 1;
      ++merged;
      for (int w : { a, c })
      {
        candidates.insert(w);
      }
    }
    return merged;
  }

  /// Gives every held doublet's point a third edge: one of the four edges of its two quads
  /// away from it, and the quad across that edge, make a hexagon, split instead by the diagonal
  /// from the point. The edge is the one whose two new quads have the best worst corner, if that
  /// betters the doublet's (a corner of about 180 degrees, often folded in the templates); never a
  /// curve's edge.
  int rotateHeld()
  {
    int rotated = 0;
    for (int v = 0; v < static_cast<int>(this->PointQuads.size()); ++v)
    {
      int q1, q2, d;
      std::array<int, 4> s;
      if (!this->held(v) || !this->isDoublet(v, q1, q2, s, d))
      {
        continue;
      }
      const std::vector<Eigen::Vector3d>& P = this->Mesh.Points;
      const Eigen::Vector3d normal =
        (quadVectorArea(P, this->Mesh.Quads[q1]) + quadVectorArea(P, this->Mesh.Quads[q2]))
          .normalized();
      double best = std::min(worstCornerAgainst(P, this->Mesh.Quads[q1], normal),
        worstCornerAgainst(P, this->Mesh.Quads[q2], normal));
      int bestQuad = -1, bestAcross = -1;
      std::array<int, 4> bestFirst{}, bestSecond{};
      for (int k : { q1, q2 })
      {
        const auto& quad = this->Mesh.Quads[k];
        const int i = cornerOf(quad, v);
        const std::array<int, 4> r{ v, quad[(i + 1) % 4], quad[(i + 2) % 4], quad[(i + 3) % 4] };
        for (int e = 1; e <= 2; ++e)
        {
          const int across = this->quadAcross(k, r[e], r[e + 1]);
          if (across < 0 || across == q1 || across == q2 ||
            (this->onFeature(r[e]) && this->onFeature(r[e + 1])))
          {
            continue;
          }
          // The hexagon: r with the edge r[e] -> r[e + 1] replaced by the far side of `across`.
          const auto& o = this->Mesh.Quads[across];
          const int at = cornerOf(o, r[e + 1]);
          std::vector<int> hexagon(r.begin(), r.begin() + e + 1);
          hexagon.push_back(o[(at + 2) % 4]);
          hexagon.push_back(o[(at + 3) % 4]);
          hexagon.insert(hexagon.end(), r.begin() + e + 1, r.end());
          std::vector<int> sorted = hexagon;
          std::sort(sorted.begin(), sorted.end());
          if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
          {
            continue;
          }
          const std::array<int, 4> first{ hexagon[0], hexagon[1], hexagon[2], hexagon[3] };
          const std::array<int, 4> second{ hexagon[0], hexagon[3], hexagon[4], hexagon[5] };
          const double worst =
            std::min(worstCornerAgainst(P, first, normal), worstCornerAgainst(P, second, normal));
          if (worst > best)
          {
            best = worst;
            bestQuad = k;
            bestAcross = across;
            bestFirst = first;
            bestSecond = second;
          }
        }
      }
      if (bestQuad >= 0)
      {
        this->replace(bestQuad, bestFirst);
        this->replace(bestAcross, bestSecond);
        ++rotated;
      }
    }
    return rotated;
  }

  void finish() const { compact(this->Mesh, this->DeadPoint, this->DeadQuad); }

private:
  /// A point a curve's edge may end at: on a curve or the boundary, or a base vertex.
  bool onFeature(int v) const
  {
    return this->Mesh.PointCurve[v] != -1 || this->Mesh.PointBaseVertex[v] >= 0;
  }

  /// The quad other than q with the edge b -> a, q having a -> b.
  int quadAcross(int q, int a, int b) const
  {
    for (int g : this->PointQuads[b])
    {
      const auto& o = this->Mesh.Quads[g];
      if (g != q && o[(cornerOf(o, b) + 1) % 4] == a)
      {
        return g;
      }
    }
    return -1;
  }

  /// Gives quad q new corners (none: drops it), keeping the points' quads up to date.
  void replace(int q, const std::optional<std::array<int, 4>>& corners)
  {
    for (int v : this->Mesh.Quads[q])
    {
      auto& quads = this->PointQuads[v];
      quads.erase(std::find(quads.begin(), quads.end(), q));
    }
    if (!corners)
    {
      this->DeadQuad[q] = 1;
      return;
    }
    this->Mesh.Quads[q] = *corners;
    for (int v : *corners)
    {
      this->PointQuads[v].push_back(q);
    }
  }

  QuadMesh& Mesh;
  const std::vector<char> Boundary;
  const std::vector<char>& Held;
  std::vector<std::vector<int>> PointQuads;
  std::vector<char> DeadPoint, DeadQuad;
};
} // namespace

DoubletReport removeDoublets(QuadMesh& mesh, const std::vector<char>& held)
{
  DoubletEditor editor(mesh, held);
  DoubletReport report;
  report.Merged = editor.mergeFree();
  report.Rotated = editor.rotateHeld();
  editor.finish();
  return report;
}

} // namespace tqm
