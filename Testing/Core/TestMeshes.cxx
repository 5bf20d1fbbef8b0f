#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <thread>

namespace tqm::test
{

int quadMeshEulerCharacteristic(int points,
  const std::vector<std::array<int, 4>>& quads,
  bool& oriented)
{
  std::map<std::pair<int, int>, int> directed;
  for (const auto& q : quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      ++directed[{ q[c], q[(c + 1) % 4] }];
    }
  }
  oriented = true;
  int edges = 0;
  for (const auto& [edge, count] : directed)
  {
    oriented = oriented && count == 1;
    const bool twin = directed.count({ edge.second, edge.first }) > 0;
    edges += twin ? (edge.first < edge.second) : 1;
  }
  return points - edges + static_cast<int>(quads.size());
}

MeshData grid(int n)
{
  MeshData m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      m.V.row(i + (n + 1) * j) << i, j, 0.0;
    }
  }
  m.F.resize(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int a = i + (n + 1) * j, b = a + 1, c = a + (n + 1), d = c + 1;
      m.F.row(f++) << a, b, d;
      m.F.row(f++) << a, d, c;
    }
  }
  return m;
}

std::vector<int> gridLine(int n, int i0, int j0, int i1, int j1)
{
  std::vector<int> path;
  const int steps = std::max(std::abs(i1 - i0), std::abs(j1 - j0));
  for (int k = 0; k <= steps; ++k)
  {
    path.push_back(i0 + (i1 - i0) * k / steps + (n + 1) * (j0 + (j1 - j0) * k / steps));
  }
  return path;
}

namespace
{
MeshData meshFrom(const std::vector<Eigen::RowVector3d>& points,
  const std::vector<std::array<int, 3>>& faces)
{
  MeshData m;
  m.V.resize(static_cast<int>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i)
  {
    m.V.row(static_cast<int>(i)) = points[i];
  }
  m.F.resize(static_cast<int>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    m.F.row(static_cast<int>(f)) << faces[f][0], faces[f][1], faces[f][2];
  }
  return m;
}
} // namespace

MeshData icosphere(int levels)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::RowVector3d> points = { { -1, t, 0 },
    { 1, t, 0 },
    { -1, -t, 0 },
    { 1, -t, 0 },
    { 0, -1, t },
    { 0, 1, t },
    { 0, -1, -t },
    { 0, 1, -t },
    { t, 0, -1 },
    { t, 0, 1 },
    { -t, 0, -1 },
    { -t, 0, 1 } };
  std::vector<std::array<int, 3>> faces = { { 0, 11, 5 },
    { 0, 5, 1 },
    { 0, 1, 7 },
    { 0, 7, 10 },
    { 0, 10, 11 },
    { 1, 5, 9 },
    { 5, 11, 4 },
    { 11, 10, 2 },
    { 10, 7, 6 },
    { 7, 1, 8 },
    { 3, 9, 4 },
    { 3, 4, 2 },
    { 3, 2, 6 },
    { 3, 6, 8 },
    { 3, 8, 9 },
    { 4, 9, 5 },
    { 2, 4, 11 },
    { 6, 2, 10 },
    { 8, 6, 7 },
    { 9, 8, 1 } };
  for (auto& p : points)
  {
    p.normalize();
  }
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b)
    {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end())
      {
        return it->second;
      }
      points.push_back((points[a] + points[b]).normalized());
      return midpoint[key] = static_cast<int>(points.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& f : faces)
    {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.push_back({ f[0], ab, ca });
      finer.push_back({ f[1], bc, ab });
      finer.push_back({ f[2], ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    faces.swap(finer);
  }
  return meshFrom(points, faces);
}

MeshData cube(int n)
{
  std::map<std::array<int, 3>, int> index; // integer lattice point -> vertex
  std::vector<Eigen::RowVector3d> points;
  std::vector<std::array<int, 3>> faces;
  auto vertex = [&](const std::array<int, 3>& q)
  {
    const auto [it, inserted] = index.emplace(q, static_cast<int>(points.size()));
    if (inserted)
    {
      points.emplace_back(2.0 * q[0] / n - 1, 2.0 * q[1] / n - 1, 2.0 * q[2] / n - 1);
    }
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side : { 0, n })
    {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          std::array<int, 3> q[4];
          for (int k = 0; k < 4; ++k)
          {
            q[k][axis] = side;
            q[k][u] = i + (k == 1 || k == 2);
            q[k][w] = j + (k >= 2);
          }
          const int a = vertex(q[0]), b = vertex(q[1]), c = vertex(q[2]), d = vertex(q[3]);
          if (side == n)
          {
            faces.push_back({ a, b, c });
            faces.push_back({ a, c, d });
          }
          else
          {
            faces.push_back({ a, c, b });
            faces.push_back({ a, d, c });
          }
        }
      }
    }
  }
  return meshFrom(points, faces);
}
int nearestVertex(const Eigen::MatrixX3d& V, const Eigen::RowVector3d& p)
{
  Eigen::Index best;
  (V.rowwise() - p).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

SurfaceMesh buildMesh(const MeshData& data)
{
  SurfaceMesh mesh;
  const Status st = SurfaceMesh::build(data.V, data.F, mesh);
  EXPECT_TRUE(st.ok()) << st.message();
  return mesh;
}

FeatureInput octahedralSites(const Eigen::MatrixX3d& V)
{
  FeatureInput input;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double sign : { 1.0, -1.0 })
    {
      Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
      p(axis) = sign;
      input.Sites.push_back(nearestVertex(V, p));
    }
  }
  return input;
}

FeatureInput cubeEdgeCurves(const MeshData& box)
{
  FeatureInput input;
  auto corner = [&](int x, int y, int z)
  { return nearestVertex(box.V, Eigen::RowVector3d(x, y, z)); };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int s : { -1, 1 })
    {
      for (int t : { -1, 1 })
      {
        int a[3], b[3];
        a[axis] = -1;
        b[axis] = 1;
        a[(axis + 1) % 3] = b[(axis + 1) % 3] = s;
        a[(axis + 2) % 3] = b[(axis + 2) % 3] = t;
        input.Curves.push_back({ corner(a[0], a[1], a[2]), corner(b[0], b[1], b[2]) });
      }
    }
  }
  return input;
}

ParallelExecutor threeThreadsBackwards(std::atomic<int>& ranges)
{
  return [&ranges](int count, int grain, const RangeWork& work)
  {
    const int pieces = (count + grain - 1) / grain;
    std::vector<std::thread> threads;
    for (int t = 0; t < 3; ++t)
    {
      threads.emplace_back(
        [&, t]()
        {
          for (int k = pieces - 1 - t; k >= 0; k -= 3)
          {
            work(k * grain, std::min(count, (k + 1) * grain));
            ++ranges;
          }
        });
    }
    for (std::thread& thread : threads)
    {
      thread.join();
    }
  };
}

} // namespace tqm::test
