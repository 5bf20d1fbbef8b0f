#include "QuadTemplates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <tuple>

namespace tqm
{

namespace
{
/// Collects the points of one template, merging equal ones (a point on a line two of its grids
/// share), and classifies them as base vertex, base edge step or inside.
class TemplateBuilder
{
public:
  TemplateBuilder(const std::vector<std::array<int, 3>>& triangles, const EdgeSegments& segments)
    : Triangles(triangles)
    , Segments(segments)
  {
  }

  /// The point with weights w of the corners of triangle t.
  int point(int t, const Eigen::Vector3d& w)
  {
    // Distinct grid points differ in weight by at least about 1 / (6 s^2) for s segments an edge,
    // far more than 2^-30 for any s below 10^4; copies of one point by rounding only: quantized
    // weights merge the copies and nothing else.
    const double q = 1 << 30;
    const std::array<long long, 3> key{
      std::llround(w(0) * q), std::llround(w(1) * q), std::llround(w(2) * q)
    };
    const auto& c = this->Triangles[t];
    // Key on the base vertices' weights, not on t's corner order: the same point seen from two
    // triangles of a regular template is one point.
    std::map<int, long long> byVertex{ { c[0], key[0] }, { c[1], key[1] }, { c[2], key[2] } };
    std::vector<std::pair<int, long long>> nonZero;
    for (const auto& [v, k] : byVertex)
    {
      if (k != 0)
      {
        nonZero.emplace_back(v, k);
      }
    }
    const auto [it, inserted] =
      this->Index.emplace(nonZero, static_cast<int>(this->Result.Points.size()));
    if (!inserted)
    {
      return it->second;
    }
    TemplatePoint p;
    p.Triangle = t;
    p.Barycentric = w;
    if (nonZero.size() == 1)
    {
      p.Kind = TemplatePoint::Where::BaseVertex;
      p.Vertex = nonZero[0].first;
    }
    else if (nonZero.size() == 2)
    {
      p.Kind = TemplatePoint::Where::BaseEdge;
      p.Edge = { nonZero[0].first, nonZero[1].first };
      const int n = this->Segments(p.Edge[0], p.Edge[1]);
      p.Step = static_cast<int>(std::llround(nonZero[1].second / q * n)); // Edge[1]'s weight
    }
    this->Result.Points.push_back(p);
    return it->second;
  }

  /// A grid of mu x mv quads over the unit square, whose point (u, v) lies in triangle
  /// triangleAt(u, v) with weights weightsAt(t, u, v).
  template<typename Weights>
  void grid(int mu,
    int mv,
    const Weights& weightsAt,
    const std::function<int(double, double)>& triangleAt)
  {
    const int row = mu + 1;
    std::vector<int> ids(row * (mv + 1));
    for (int j = 0; j <= mv; ++j)
    {
      for (int i = 0; i <= mu; ++i)
      {
        const double u = static_cast<double>(i) / mu, v = static_cast<double>(j) / mv;
        const int t = triangleAt(u, v);
        ids[i + row * j] = this->point(t, weightsAt(t, u, v));
      }
    }
    for (int j = 0; j < mv; ++j)
    {
      for (int i = 0; i < mu; ++i)
      {
        const int k = i + row * j;
        this->Result.Quads.push_back({ ids[k], ids[k + 1], ids[k + row + 1], ids[k + row] });
        this->Result.QuadTriangle.push_back(triangleAt((i + 0.5) / mu, (j + 0.5) / mv));
      }
    }
  }

  QuadTemplate Result;

private:
  const std::vector<std::array<int, 3>>& Triangles;
  const EdgeSegments& Segments;
  std::map<std::vector<std::pair<int, long long>>, int> Index;
};

/// Weights in triangle t's corner order from weights of named base vertices.
Eigen::Vector3d inCornerOrder(const std::array<int, 3>& corners,
  std::initializer_list<std::pair<int, double>> weights)
{
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  for (const auto& [vertex, weight] : weights)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (corners[c] == vertex)
      {
        w(c) += weight;
      }
    }
  }
  return w;
}
} // namespace

std::array<int, 4> pairQuad(const std::vector<std::array<int, 3>>& triangles, int first, int second)
{
  const auto& f = triangles[first];
  const auto& s = triangles[second];
  for (int k = 0; k < 3; ++k)
  {
    const int x = f[k], y = f[(k + 1) % 3];
    for (int l = 0; l < 3; ++l)
    {
      if (s[l] == y && s[(l + 1) % 3] == x)
      {
        return { x, s[(l + 2) % 3], y, f[(k + 2) % 3] };
      }
    }
  }
  return { -1, -1, -1, -1 };
}

QuadTemplate regularTemplate(const std::vector<std::array<int, 3>>& triangles,
  int first,
  int second,
  const EdgeSegments& segments)
{
  const auto& f = triangles[first];
  const auto& s = triangles[second];
  const std::array<int, 4> quad = pairQuad(triangles, first, second);
  const int a = quad[0], d = quad[1], b = quad[2], c = quad[3];
  TemplateBuilder builder(triangles, segments);
  builder.Result.Type = TemplateType::Regular;
  builder.Result.Triangles = { first, second };
  // The square a (0, 0), d (1, 0), b (1, 1), c (0, 1): below its diagonal a-b lies (a, d, b).
  const auto triangleAt = [&](double u, double v) { return u >= v ? second : first; };
  const auto weightsAt = [&](int t, double u, double v)
  {
    return t == second ? inCornerOrder(s, { { a, 1.0 - u }, { d, u - v }, { b, v } })
                       : inCornerOrder(f, { { a, 1.0 - v }, { b, u }, { c, v - u } });
  };
  builder.grid(segments(a, d), segments(a, c), weightsAt, triangleAt);
  return builder.Result;
}

int automaticTemplateResolution(int surfaceVertexCount, int baseTriangleCount)
{
  const double n =
    std::sqrt(static_cast<double>(surfaceVertexCount) / std::max(1, baseTriangleCount));
  return std::clamp(2 * static_cast<int>(std::lround(n / 2.0)), 2, 64);
}

Status coarseTemplateResolution(int resolution, int split, int& coarse)
{
  coarse = resolution;
  if (split < 1 || resolution % split != 0)
  {
    return Status::Error("the resolution " + std::to_string(resolution) +
      " is not a multiple of the coarse-to-fine split " + std::to_string(split));
  }
  coarse = resolution / split;
  return Status();
}

int coarseToFineSplit(int requested, bool adaptive, bool adjustable, int& resolution)
{
  if (requested > 0 || adaptive)
  {
    return std::max(1, requested);
  }
  // Below these the coarse mesh is too coarse for thin parts of the surface (armadillo and
  // camelhead split by 2 from resolutions 6 and 8 missed them by 1.1 and 1.7 % of the diagonal).
  constexpr std::array<std::pair<int, int>, 2> smallest = { { { 4, 32 }, { 2, 24 } } };
  if (resolution < smallest.back().second)
  {
    return 1;
  }
  for (const auto& [split, from] : smallest)
  {
    for (int change : { 0, 2, -2 })
    {
      const int r = resolution + change;
      if ((change == 0 || adjustable) && r >= from && r % (2 * split) == 0)
      {
        resolution = r;
        return split;
      }
    }
  }
  return 1;
}

Status checkUniformResolution(const std::vector<int>& partner, int resolution)
{
  const auto unpaired = std::find(partner.begin(), partner.end(), -1);
  if (resolution % 2 != 0 && unpaired != partner.end())
  {
    return Status::Error("triangle " + std::to_string(unpaired - partner.begin()) +
      " of T is unpaired and its singular template needs an even resolution, not " +
      std::to_string(resolution));
  }
  return Status();
}

bool singularTemplateFits(int sab, int sbc, int sca)
{
  return (sab + sbc + sca) % 2 == 0 && sab < sbc + sca && sbc < sca + sab && sca < sab + sbc;
}

QuadTemplate singularTemplate(const std::vector<std::array<int, 3>>& triangles,
  int t,
  const EdgeSegments& segments)
{
  TemplateBuilder builder(triangles, segments);
  builder.Result.Type = TemplateType::Singular;
  builder.Result.Triangles = { t };
  const auto& c = triangles[t];
  // side[k]: the segments from corner k to corner k + 1. The grid at corner k has along[k] of
  // them towards corner k + 1 and along[k + 1] towards corner k - 1 (so side k is along[k] from
  // corner k and along[k + 2] from corner k + 1).
  std::array<int, 3> side{}, along{};
  for (int k = 0; k < 3; ++k)
  {
    side[k] = segments(c[k], c[(k + 1) % 3]);
  }
  for (int k = 0; k < 3; ++k)
  {
    along[k] = (side[k] + side[(k + 1) % 3] - side[(k + 2) % 3]) / 2;
  }
  // The point on side k, along[k] segments from corner k; the centre, the mean of the three.
  std::array<Eigen::Vector3d, 3> onSide;
  for (int k = 0; k < 3; ++k)
  {
    const double s = static_cast<double>(along[k]) / side[k];
    onSide[k] = (1.0 - s) * Eigen::Vector3d::Unit(k) + s * Eigen::Vector3d::Unit((k + 1) % 3);
  }
  const Eigen::Vector3d centre = (onSide[0] + onSide[1] + onSide[2]) / 3.0;
  for (int k = 0; k < 3; ++k)
  {
    // The grid at corner k: corner, point towards the next, centre, point from the previous.
    const Eigen::Vector3d p00 = Eigen::Vector3d::Unit(k);
    const Eigen::Vector3d& p10 = onSide[k];
    const Eigen::Vector3d& p01 = onSide[(k + 2) % 3];
    const auto weightsAt = [&](int, double u, double v) -> Eigen::Vector3d
    { return (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * centre + (1 - u) * v * p01; };
    builder.grid(along[k], along[(k + 1) % 3], weightsAt, [t](double, double) { return t; });
  }
  return builder.Result;
}

} // namespace tqm
