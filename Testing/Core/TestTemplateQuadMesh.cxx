// Stage 3 on code-made surfaces: templates, the conforming quad mesh and its placement.
#include "AdaptiveResolution.h"
#include "BaseTriangulationConstruction.h"
#include "CornerAngle.h"
#include "NearestRectangle.h"
#include "QuadCorners.h"
#include "QuadMeshRefinement.h"
#include "QuadMeshSmoothing.h"
#include "QuadMeshStatistics.h"
#include "QuadSurfaceDistance.h"
#include "QuadTemplates.h"
#include "SurfaceProjector.h"
#include "TangentPlaneSystem.h"
#include "TemplateQuadMesh.h"
#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>

using namespace tqm;

namespace
{
/// The closest point of the cube [-1, 1]^3's surface to a point near it, with its face's normal.
Eigen::Vector3d ontoCube(const Eigen::Vector3d& p, int&, Eigen::Vector3d& normal)
{
  int axis;
  p.cwiseAbs().maxCoeff(&axis);
  Eigen::Vector3d q = p.cwiseMax(-1.0).cwiseMin(1.0);
  q(axis) = p(axis) > 0 ? 1.0 : -1.0;
  normal = Eigen::Vector3d::Unit(axis) * q(axis);
  return q;
}

struct Staged
{
  BaseTriangulationResult Stage2;
  BaseDomain Domain;
  TemplateArrangement Arrangement;
  QuadMesh Quads;
};

void quadMesh(const SurfaceMesh& mesh,
  const FeatureInput& input,
  int n,
  MatchingMode mode,
  Staged& s)
{
  ASSERT_TRUE(constructBaseTriangulation(mesh, input, BaseTriangulationOptions(), s.Stage2).ok());
  ASSERT_TRUE(
    baseDomainFromLayout(s.Stage2.Mesh, s.Stage2.Triangulation, s.Stage2.Layout, s.Domain).ok());
  std::vector<std::array<int, 2>> aligned;
  for (size_t e = 0; e < s.Domain.Edges.size(); ++e)
  {
    if (s.Domain.EdgeCurve[e] != -1)
    {
      aligned.push_back(s.Domain.Edges[e]);
    }
  }
  TemplateArrangementOptions options;
  options.Mode = mode;
  ASSERT_TRUE(arrangeTemplates(
    s.Domain.Vertices, s.Domain.Triangles, s.Domain.cornerAngles(), aligned, options, s.Arrangement)
                .ok());
  const Status st = buildTemplateQuadMesh(s.Domain, s.Arrangement, n, s.Quads);
  ASSERT_TRUE(st.ok()) << st.message();
}

/// The distance from p to the surface, by testing every face.
double distanceByEveryFace(const SurfaceMesh& mesh, const Eigen::Vector3d& p)
{
  const auto& F = mesh.faces();
  const auto& X = mesh.positions();
  double best = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    best = std::min(
      best, (closestPointOnTriangle(p, X.row(F(f, 0)), X.row(F(f, 1)), X.row(F(f, 2))) - p).norm());
  }
  return best;
}

/// Closed, edge-manifold, consistently oriented, no repeated point, the given Euler
/// characteristic; valences as the arrangement predicts.
void expectValidClosedQuadMesh(const Staged& s, int euler)
{
  const QuadMesh& q = s.Quads;
  std::map<std::pair<int, int>, int> directed;
  std::vector<int> valence(q.Points.size(), 0);
  for (const auto& quad : q.Quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      EXPECT_EQ(++directed[std::make_pair(quad[c], quad[(c + 1) % 4])], 1);
      ++valence[quad[c]];
    }
  }
  for (const auto& [edge, count] : directed)
  {
    EXPECT_EQ(directed.count({ edge.second, edge.first }), 1u) << "open or misoriented edge";
  }
  const int V = static_cast<int>(q.Points.size()), E = static_cast<int>(directed.size()) / 2;
  EXPECT_EQ(V - E + static_cast<int>(q.Quads.size()), euler);
  int defect = 0;
  for (int v : valence)
  {
    defect += 4 - v;
  }
  EXPECT_EQ(defect, 4 * euler);
  std::set<std::array<long long, 3>> seen;
  for (const auto& p : q.Points)
  {
    EXPECT_TRUE(
      seen
        .insert({ std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9) })
        .second)
      << "two points at " << p.transpose();
  }
  // Valences: a base vertex has one quad per triangle around it, less one per paired triangle pair
  // whose shared edge ends there; a singular template's centre has 3; every other point 4.
  std::vector<int> expected(s.Domain.Vertices.size(), 0);
  for (const auto& t : s.Domain.Triangles)
  {
    for (int v : t)
    {
      ++expected[v];
    }
  }
  for (int t = 0; t < static_cast<int>(s.Domain.Triangles.size()); ++t)
  {
    const int u = s.Arrangement.Partner[t];
    if (u > t)
    {
      for (int a : s.Domain.Triangles[t])
      {
        for (int b : s.Domain.Triangles[u])
        {
          expected[a] -= a == b;
        }
      }
    }
  }
  int valenceThree = 0;
  for (size_t v = 0; v < q.Points.size(); ++v)
  {
    if (q.PointBaseVertex[v] >= 0)
    {
      EXPECT_EQ(valence[v], expected[q.PointBaseVertex[v]])
        << "base vertex " << q.PointBaseVertex[v];
    }
    else if (valence[v] != 4)
    {
      EXPECT_EQ(valence[v], 3);
      ++valenceThree;
    }
  }
  EXPECT_EQ(valenceThree, s.Arrangement.SingularCount);
}
} // namespace

TEST(TemplateQuadMesh, OctahedralSitesGiveAClosedQuadSphere)
{
  const test::MeshData sphere = test::icosphere(4);
  const SurfaceMesh mesh = test::buildMesh(sphere);
  const FeatureInput input = test::octahedralSites(sphere.V);
  Staged s;
  ASSERT_NO_FATAL_FAILURE(
    quadMesh(mesh, input, 4, MatchingMode::MaximumWeightOfMaximumCardinality, s));
  EXPECT_EQ(s.Arrangement.PairCount, 4); // the octahedron's dual (a cube) has a perfect matching
  EXPECT_EQ(s.Quads.Quads.size(), 4u * 16u);
  expectValidClosedQuadMesh(s, 2);
  // Every point on the unit sphere, up to the mesh's chordal error.
  for (const auto& p : s.Quads.Points)
  {
    EXPECT_NEAR(p.norm(), 1.0, 0.01);
  }
}

TEST(BaseDomain, PatchCornersAddUpToTheSurfacesAngleAtEveryBaseVertex)
{
  // The patches tile the surface around a base vertex, so their corner angles there add up to the
  // mesh's total angle at that vertex (less than 2 pi on the sphere), and a patch's three add up to
  // more than pi (the sphere is positively curved).
  const test::MeshData sphere = test::icosphere(4);
  const SurfaceMesh mesh = test::buildMesh(sphere);
  Staged s;
  ASSERT_NO_FATAL_FAILURE(quadMesh(
    mesh, test::octahedralSites(sphere.V), 2, MatchingMode::MaximumWeightOfMaximumCardinality, s));
  const Eigen::MatrixX3d& X = s.Stage2.Mesh.positions();
  const Eigen::MatrixX3i& F = s.Stage2.Mesh.faces();
  std::vector<double> total(X.rows(), 0.0);
  for (int f = 0; f < F.rows(); ++f)
  {
    for (int j = 0; j < 3; ++j)
    {
      const Eigen::Vector3d u = X.row(F(f, (j + 1) % 3)) - X.row(F(f, j));
      const Eigen::Vector3d v = X.row(F(f, (j + 2) % 3)) - X.row(F(f, j));
      total[F(f, j)] += std::atan2(u.cross(v).norm(), u.dot(v));
    }
  }
  const std::vector<std::array<double, 3>> angles = s.Domain.cornerAngles();
  ASSERT_EQ(angles.size(), s.Domain.Triangles.size());
  std::vector<double> around(s.Domain.Vertices.size(), 0.0);
  for (size_t t = 0; t < angles.size(); ++t)
  {
    EXPECT_GT(angles[t][0] + angles[t][1] + angles[t][2], M_PI + 0.1) << "triangle " << t;
    for (int k = 0; k < 3; ++k)
    {
      around[s.Domain.Triangles[t][k]] += angles[t][k];
    }
  }
  for (size_t b = 0; b < around.size(); ++b)
  {
    const int v = s.Stage2.Triangulation.Vertices[b].MeshVertex;
    EXPECT_NEAR(around[b], total[v], 1e-9) << "base vertex " << b;
    EXPECT_LT(around[b], 2.0 * M_PI);
  }
}

TEST(TemplateArrangement, AConcaveCornerBetweenCurvesIsNotPaired)
{
  // The octahedron (every vertex of degree 4): triangles t = (a, b, c) and u = (b, a, d) share
  // (a, b). Their straight corners at a add up to 120 degrees. Give their patches 100 degrees
  // each there: with curves along (a, c) and (a, d), which fix the quad's corner, the pair would
  // have a 200-degree corner and is left out; without the curves the straight angle judges.
  const std::vector<Eigen::Vector3d> x{ Eigen::Vector3d::UnitX(),
    Eigen::Vector3d::UnitY(),
    Eigen::Vector3d::UnitZ(),
    -Eigen::Vector3d::UnitX(),
    -Eigen::Vector3d::UnitY(),
    -Eigen::Vector3d::UnitZ() };
  const std::vector<std::array<int, 3>> triangles{ { 0, 1, 2 },
    { 1, 3, 2 },
    { 3, 4, 2 },
    { 4, 0, 2 },
    { 1, 0, 5 },
    { 3, 1, 5 },
    { 4, 3, 5 },
    { 0, 4, 5 } };
  const int a = 0, c = 2, d = 5; // t = triangle 0 (a, b = 1, c), u = triangle 4 (b, a, d)
  const std::array<double, 3> straight{ M_PI / 3, M_PI / 3, M_PI / 3 };
  std::vector<std::array<double, 3>> angles(triangles.size(), straight);
  angles[0][0] = angles[4][1] = 100.0 * M_PI / 180.0; // both corners at a
  const auto paired = [&](const std::vector<std::array<int, 2>>& curves)
  {
    TemplateArrangement arrangement;
    EXPECT_TRUE(
      arrangeTemplates(x, triangles, angles, curves, TemplateArrangementOptions(), arrangement)
        .ok());
    for (const auto& e : arrangement.DualEdges)
    {
      if (e == std::array<int, 2>{ 0, 4 })
      {
        return true;
      }
    }
    return false;
  };
  EXPECT_FALSE(paired({ { a, c }, { a, d } }));
  EXPECT_TRUE(paired({}));
  EXPECT_TRUE(paired({ { a, c } })); // one curve: smoothing still moves the other side
  angles[0][0] = angles[4][1] = straight[0];
  EXPECT_TRUE(paired({ { a, c }, { a, d } }));
  const int b = 1; // the wide corner at b instead: curves at a do not fix it, curves at b do
  angles[0][1] = angles[4][0] = 100.0 * M_PI / 180.0;
  EXPECT_TRUE(paired({ { a, c }, { a, d } }));
  EXPECT_FALSE(paired({ { b, c }, { b, d } }));
}

TEST(QuadTemplates, SingularTemplateSplitsUnequalSides)
{
  // Sides of 6, 4 and 4 segments: grids of 3 x 1, 1 x 3 and 3 x 3 at the corners (u = 3, v = 1,
  // w = 3), every step of every side exactly once, a disk, every quad oriented like the triangle.
  EXPECT_TRUE(singularTemplateFits(6, 4, 4));
  EXPECT_FALSE(singularTemplateFits(8, 4, 4)); // not shorter than the other two
  EXPECT_FALSE(singularTemplateFits(5, 4, 4)); // odd
  const std::vector<std::array<int, 3>> triangles{ { 0, 1, 2 } };
  const std::map<std::pair<int, int>, int> side{
    { { 0, 1 }, 6 }, { { 1, 2 }, 4 }, { { 0, 2 }, 4 }
  };
  const EdgeSegments segments = [&](int a, int b) { return side.at(std::minmax(a, b)); };
  const QuadTemplate q = singularTemplate(triangles, 0, segments);
  EXPECT_EQ(q.Quads.size(), 15u);
  std::map<std::pair<int, int>, std::set<int>> steps;
  for (const TemplatePoint& p : q.Points)
  {
    if (p.Kind == TemplatePoint::Where::BaseEdge)
    {
      EXPECT_TRUE(steps[std::make_pair(p.Edge[0], p.Edge[1])].insert(p.Step).second);
    }
  }
  for (const auto& [edge, count] : side)
  {
    EXPECT_EQ(steps[edge].size(), static_cast<size_t>(count - 1));
    EXPECT_EQ(*steps[edge].begin(), 1);
    EXPECT_EQ(*steps[edge].rbegin(), count - 1);
  }
  std::set<std::pair<int, int>> edges;
  for (const auto& quad : q.Quads)
  {
    double area = 0.0; // in the plane of the weights of corners 1 and 2
    for (int c = 0; c < 4; ++c)
    {
      const Eigen::Vector3d& a = q.Points[quad[c]].Barycentric;
      const Eigen::Vector3d& b = q.Points[quad[(c + 1) % 4]].Barycentric;
      area += a(1) * b(2) - a(2) * b(1);
      edges.insert(std::minmax(quad[c], quad[(c + 1) % 4]));
    }
    EXPECT_GT(area, 0.0);
  }
  EXPECT_EQ(static_cast<int>(q.Points.size() - edges.size() + q.Quads.size()), 1);
}

TEST(QuadTemplates, RegularTemplateIsAGridOfItsTwoCounts)
{
  // Triangles (0, 1, 2) and (1, 0, 3) make the quad (0, 3, 1, 2): 3 segments on (0, 3) and (2, 1),
  // 5 on (0, 2) and (3, 1), 15 (a common multiple) on the diagonal (0, 1).
  const std::vector<std::array<int, 3>> triangles{ { 0, 1, 2 }, { 1, 0, 3 } };
  EXPECT_EQ(pairQuad(triangles, 0, 1), (std::array<int, 4>{ 0, 3, 1, 2 }));
  const std::map<std::pair<int, int>, int> side{
    { { 0, 3 }, 3 }, { { 1, 2 }, 3 }, { { 0, 2 }, 5 }, { { 1, 3 }, 5 }, { { 0, 1 }, 15 }
  };
  const QuadTemplate q =
    regularTemplate(triangles, 0, 1, [&](int a, int b) { return side.at(std::minmax(a, b)); });
  EXPECT_EQ(q.Quads.size(), 15u);
  std::map<std::pair<int, int>, int> points;
  for (const TemplatePoint& p : q.Points)
  {
    if (p.Kind == TemplatePoint::Where::BaseEdge)
    {
      ++points[{ p.Edge[0], p.Edge[1] }];
    }
  }
  EXPECT_EQ(points[std::make_pair(0, 3)], 2);
  EXPECT_EQ(points[std::make_pair(1, 2)], 2);
  EXPECT_EQ(points[std::make_pair(0, 2)], 4);
  EXPECT_EQ(points[std::make_pair(1, 3)], 4);
  EXPECT_EQ(points[std::make_pair(0, 1)], 0); // a 3 x 5 grid's diagonal meets no inner point
}

TEST(QuadTemplates, CoarseToFineSplitsLargeResolutionsIntoEvenCoarseOnes)
{
  struct Case
  {
    int Requested;
    bool Adaptive, Adjustable;
    int Resolution, Split, Resolved;
  };
  for (const Case& c : { Case{ 0, false, true, 22, 1, 22 }, // small: none
         Case{ 0, false, true, 24, 2, 24 },                 // 2 from 24, coarse 12
         Case{ 0, false, true, 26, 2, 28 },                 // 26 / 2 is odd: 28
         Case{ 0, false, true, 28, 2, 28 },                 // 28 / 4 is odd, 24 and 32 too far: 2
         Case{ 0, false, true, 30, 4, 32 },                 // 32 / 4 = 8
         Case{ 0, false, true, 38, 4, 40 },                 // the next multiple of 8 first
         Case{ 0, false, true, 34, 4, 32 },                 // the one below when the next is not
         Case{ 0, false, false, 38, 1, 38 }, // a given resolution stays, 19 odd: none
         Case{ 0, false, false, 36, 2, 36 },
         Case{ 0, true, true, 40, 1, 40 },  // adaptive: none
         Case{ 3, false, true, 30, 3, 30 }, // a requested split stands
         Case{ 1, false, true, 64, 1, 64 } })
  {
    int resolution = c.Resolution;
    EXPECT_EQ(tqm::coarseToFineSplit(c.Requested, c.Adaptive, c.Adjustable, resolution), c.Split)
      << c.Resolution;
    EXPECT_EQ(resolution, c.Resolved) << c.Resolution;
  }
}

TEST(AdaptiveResolution, RaisesAnUnpairedTriangleUntilItFits)
{
  // Sides 6, 1 and 1 long (mean 8/3) at mean count 4: 6, 2 and 2 (even, around an unpaired
  // triangle), which do not fit (2 + 2 <= 6); the shortest side is raised until they do: 6, 4, 4.
  const std::vector<std::array<int, 3>> triangles{ { 0, 1, 2 } };
  const std::vector<std::array<int, 2>> edges{ { 0, 1 }, { 1, 2 }, { 0, 2 } };
  std::vector<int> segments;
  ASSERT_TRUE(adaptiveResolution(triangles, edges, { 6.0, 1.0, 1.0 }, { -1 }, 4, segments).ok());
  EXPECT_EQ(segments, (std::vector<int>{ 6, 4, 4 }));
  EXPECT_TRUE(singularTemplateFits(segments[0], segments[1], segments[2]));
}

TEST(AdaptiveResolution, PairsShareCountsAcrossTheirQuadAndTheDiagonalTakesAMultiple)
{
  // The pair (0, 1, 2) + (1, 0, 3) is the quad (0, 3, 1, 2): sides (0, 3) and (2, 1) 1 long,
  // (0, 2) and (3, 1) 2 and 2.5 (mean 6.5 / 4 = 1.625). At mean count 4: 4 sqrt(1 / 1.625) = 3.1
  // -> 3 and 4 sqrt(2.25 / 1.625) = 4.7 -> 5 (odd: no unpaired triangle), the diagonal lcm = 15.
  const std::vector<std::array<int, 3>> triangles{ { 0, 1, 2 }, { 1, 0, 3 } };
  const std::vector<std::array<int, 2>> edges{ { 0, 3 }, { 1, 2 }, { 0, 2 }, { 1, 3 }, { 0, 1 } };
  std::vector<int> segments;
  ASSERT_TRUE(
    adaptiveResolution(triangles, edges, { 1.0, 1.0, 2.0, 2.5, 2.0 }, { 1, 0 }, 4, segments).ok());
  EXPECT_EQ(segments, (std::vector<int>{ 3, 3, 5, 5, 15 }));
  // Inconsistent input is refused, naming what is wrong.
  Status st =
    adaptiveResolution(triangles, { { 0, 3 }, { 1, 2 } }, { 1.0, 1.0 }, { 1, 0 }, 4, segments);
  EXPECT_NE(st.message().find("triangle 0 of T is no edge"), std::string::npos) << st.message();
  EXPECT_TRUE(segments.empty());
  const std::vector<std::array<int, 3>> apart{ { 0, 1, 2 }, { 3, 4, 5 } };
  const std::vector<std::array<int, 2>> apartEdges{
    { 0, 1 }, { 1, 2 }, { 0, 2 }, { 3, 4 }, { 4, 5 }, { 3, 5 }
  };
  st = adaptiveResolution(apart, apartEdges, std::vector<double>(6, 1.0), { 1, 0 }, 4, segments);
  EXPECT_NE(st.message().find("share no edge"), std::string::npos) << st.message();
}

TEST(ShortEdgeResolution, OnlyShortClassesGetFewerSegments)
{
  // Two unpaired triangles sharing edge (1, 2): lengths 1 (mean of the five 0.8). Edge (0, 1) is
  // 0.05 long: below 0.15 x 0.8 = 0.12, so 8 sqrt(0.05 / 0.12) = 5.2 -> 6 (even: unpaired); the
  // others keep 8. (0, 2) 0.98 and (1, 2) 0.97: not short. A lone short side raises nothing (6 + 8
  // > 8).
  const std::vector<std::array<int, 3>> triangles{ { 0, 1, 2 }, { 2, 1, 3 } };
  const std::vector<std::array<int, 2>> edges{ { 0, 1 }, { 1, 2 }, { 0, 2 }, { 1, 3 }, { 2, 3 } };
  const std::vector<double> length{ 0.05, 0.97, 0.98, 1.0, 1.0 };
  std::vector<int> segments;
  ASSERT_TRUE(shortEdgeResolution(triangles, edges, length, { -1, -1 }, 8, 0.15, segments).ok());
  EXPECT_EQ(segments, (std::vector<int>{ 6, 8, 8, 8, 8 }));
  // Ratio 0 (or no class that short): the resolution everywhere, the uniform templates' counts.
  ASSERT_TRUE(shortEdgeResolution(triangles, edges, length, { -1, -1 }, 8, 0.0, segments).ok());
  EXPECT_EQ(segments, std::vector<int>(5, 8));
  // Much shorter: the fewest a singular template takes, then raised to fit (2 + 8 > 8 fits).
  ASSERT_TRUE(shortEdgeResolution(
    triangles, edges, { 0.001, 0.97, 0.98, 1.0, 1.0 }, { -1, -1 }, 8, 0.15, segments)
                .ok());
  EXPECT_EQ(segments[0], 2);
  // Like the uniform count, an odd resolution needs every triangle paired.
  const Status st = shortEdgeResolution(triangles, edges, length, { -1, -1 }, 7, 0.15, segments);
  EXPECT_NE(st.message().find("triangle 0 of T is unpaired"), std::string::npos) << st.message();
  EXPECT_TRUE(segments.empty());
  // Paired, an odd resolution works: the quad (0, 1, 3, 2) ties (0, 1) to (2, 3), mean 0.525, and
  // (1, 3) to (0, 2): neither short against 0.15 x 0.7575 (the diagonal (1, 2) left out), so 7,
  // and the diagonal 7.
  ASSERT_TRUE(shortEdgeResolution(triangles, edges, length, { 1, 0 }, 7, 0.15, segments).ok());
  EXPECT_EQ(segments, std::vector<int>(5, 7));
}

TEST(AdaptiveResolution, CountsFitTheTemplatesOnAStagedSphere)
{
  // Octahedral sites and three more near one of them: the counts give a valid closed quad mesh.
  // (Every triangle is paired here and the chains of opposite sides join all edges into one
  // class, so one count; the hex nut's creases get different ones, test
  // vtkQuadTemplateArrangement.AdaptiveResolutionFollowsTheEdgesAndTheCreases.) Counts that break
  // a template are refused, naming the pair.
  const test::MeshData sphere = test::icosphere(4);
  const SurfaceMesh mesh = test::buildMesh(sphere);
  FeatureInput input = test::octahedralSites(sphere.V);
  for (const Eigen::RowVector3d& p : { Eigen::RowVector3d(0.3, 0.2, 0.93),
         Eigen::RowVector3d(-0.25, 0.3, 0.92),
         Eigen::RowVector3d(0.1, -0.35, 0.93) })
  {
    input.Sites.push_back(test::nearestVertex(sphere.V, p.normalized()));
  }
  Staged s;
  ASSERT_NO_FATAL_FAILURE(
    quadMesh(mesh, input, 2, MatchingMode::MaximumWeightOfMaximumCardinality, s));
  std::vector<int> segments;
  ASSERT_TRUE(adaptiveResolution(
    s.Domain.Triangles, s.Domain.Edges, s.Domain.edgeLengths(), s.Arrangement.Partner, 6, segments)
                .ok());
  ASSERT_EQ(segments.size(), s.Domain.Edges.size());
  const Status st = buildTemplateQuadMesh(s.Domain, s.Arrangement, segments, s.Quads);
  ASSERT_TRUE(st.ok()) << st.message();
  expectValidClosedQuadMesh(s, 2);
  int first = 0;
  while (s.Arrangement.Partner[first] < first)
  {
    ++first;
  }
  const std::array<int, 4> q = pairQuad(s.Domain.Triangles, first, s.Arrangement.Partner[first]);
  for (const auto& [a, b, what] : { std::make_tuple(q[0], q[2], "no multiple"),
         std::make_tuple(q[0], q[1], "opposite sides have different segments") })
  {
    std::vector<int> broken = segments;
    broken[s.Domain.findEdge(a, b)] += 1;
    Staged t = s;
    const Status refused = buildTemplateQuadMesh(t.Domain, t.Arrangement, broken, t.Quads);
    EXPECT_NE(refused.message().find(what), std::string::npos) << refused.message();
    EXPECT_NE(
      refused.message().find("triangles " + std::to_string(first) + " and "), std::string::npos)
      << refused.message();
  }
}

TEST(TemplateQuadMesh, CubeEdgesAreChainsOfQuadEdges)
{
  const test::MeshData box = test::cube(8);
  const SurfaceMesh mesh = test::buildMesh(box);
  const FeatureInput input = test::cubeEdgeCurves(box);
  Staged s;
  ASSERT_NO_FATAL_FAILURE(
    quadMesh(mesh, input, 4, MatchingMode::MaximumWeightOfMaximumCardinality, s));
  EXPECT_EQ(s.Arrangement.PairCount, 6); // the two triangles of every square
  EXPECT_EQ(s.Arrangement.SingularCount, 0);
  expectValidClosedQuadMesh(s, 2);
  // Each of the 12 edges: 3 points inside it, on the cube's edge (two coordinates +-1).
  std::map<int, int> onCurve;
  for (size_t v = 0; v < s.Quads.Points.size(); ++v)
  {
    if (s.Quads.PointCurve[v] >= 0)
    {
      ++onCurve[s.Quads.PointCurve[v]];
      const Eigen::Vector3d p = s.Quads.Points[v];
      EXPECT_EQ((p.array().abs() > 1.0 - 1e-12).count(), 2) << p.transpose();
    }
  }
  EXPECT_EQ(onCurve.size(), 12u);
  for (const auto& [curve, count] : onCurve)
  {
    EXPECT_EQ(count, 3) << "curve " << curve;
  }
  // Every quad lies in one face of the cube (flat): the cube's edges are quad edges.
  for (const auto& quad : s.Quads.Quads)
  {
    int flatAxes = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      bool same = true;
      for (int c = 1; c < 4; ++c)
      {
        same =
          same && std::abs(s.Quads.Points[quad[c]](axis) - s.Quads.Points[quad[0]](axis)) < 1e-12;
      }
      flatAxes += same;
    }
    EXPECT_GE(flatAxes, 1);
  }
}

TEST(TemplateQuadMesh, OddResolutionWithSingularTrianglesIsAnError)
{
  // An arrangement with an unpaired triangle at an odd resolution.
  BaseDomain domain;
  domain.Triangles = { { 0, 1, 2 } };
  TemplateArrangement arrangement;
  arrangement.Partner = { -1 };
  arrangement.SingularCount = 1;
  QuadMesh q;
  const Status st = buildTemplateQuadMesh(domain, arrangement, 3, q);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("triangle 0 of T is unpaired"), std::string::npos) << st.message();
}

namespace
{
/// Mean deviation of the quads' corner angles from 90 degrees, and the smallest scaled Jacobian.
std::pair<double, double> cornerQuality(const QuadMesh& q)
{
  double deviation = 0.0, smallest = 1.0;
  for (const auto& quad : q.Quads)
  {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int c = 0; c < 4; ++c)
    {
      n += (q.Points[quad[(c + 1) % 4]] - q.Points[quad[c]])
             .cross(q.Points[quad[(c + 3) % 4]] - q.Points[quad[c]]);
    }
    n.normalize();
    for (int c = 0; c < 4; ++c)
    {
      const Eigen::Vector3d e1 = q.Points[quad[(c + 1) % 4]] - q.Points[quad[c]];
      const Eigen::Vector3d e2 = q.Points[quad[(c + 3) % 4]] - q.Points[quad[c]];
      deviation += std::abs(90.0 - std::acos(e1.normalized().dot(e2.normalized())) * 180.0 / M_PI);
      smallest = std::min(smallest, cornerScaledJacobian(q.Points, quad, c, n));
    }
  }
  return { deviation / (4.0 * q.Quads.size()), smallest };
}

/// Constraints as the pipeline sets them: base vertices fixed, curve points on their curve.
std::vector<PointConstraint> constraintsOf(const QuadMesh& q)
{
  std::vector<PointConstraint> constraints(q.Points.size());
  for (size_t v = 0; v < q.Points.size(); ++v)
  {
    constraints[v].Kind = q.PointBaseVertex[v] >= 0
      ? PointConstraint::Fixed
      : (q.PointCurve[v] >= 0 ? q.PointCurve[v] : PointConstraint::Free);
  }
  return constraints;
}
} // namespace

TEST(QuadMeshSmoothing, KeepsTheSphereAndSquaresItsQuads)
{
  const test::MeshData sphere = test::icosphere(4);
  Staged s;
  ASSERT_NO_FATAL_FAILURE(quadMesh(test::buildMesh(sphere),
    test::octahedralSites(sphere.V),
    8,
    MatchingMode::MaximumWeightOfMaximumCardinality,
    s));
  const auto [deviationBefore, jacobianBefore] = cornerQuality(s.Quads);
  std::vector<Eigen::Vector3d> points = s.Quads.Points;
  const SurfaceProjection onSphere = [](const Eigen::Vector3d& p, int&, Eigen::Vector3d& normal)
  {
    normal = p.normalized();
    return normal;
  };
  QuadMeshSmoothingReport report;
  ASSERT_TRUE(smoothQuadMesh(points,
    s.Quads.Quads,
    constraintsOf(s.Quads),
    {},
    onSphere,
    {},
    QuadMeshSmoothingOptions(),
    report)
                .ok());
  QuadMesh smoothed = s.Quads;
  smoothed.Points = points;
  const auto [deviationAfter, jacobianAfter] = cornerQuality(smoothed);
  // Stage 3's placement through the coarse patches leaves a slightly folded corner here; the
  // smoothing straightens it and folds nothing.
  EXPECT_LT(jacobianBefore, 0.0);
  EXPECT_GT(jacobianAfter, 0.0);
  EXPECT_LT(deviationAfter, deviationBefore);
  for (size_t v = 0; v < points.size(); ++v)
  {
    if (points[v] != s.Quads.Points[v])
    {
      EXPECT_NEAR(points[v].norm(), 1.0, 1e-12) << "moved points are on the sphere";
    }
    if (s.Quads.PointBaseVertex[v] >= 0)
    {
      EXPECT_EQ(points[v], s.Quads.Points[v]) << "base vertices stay";
    }
  }
  EXPECT_GT(report.Iterations, 0);
}

TEST(QuadMeshSmoothing, CurvePointsSlideAlongTheCubeEdges)
{
  const test::MeshData box = test::cube(8);
  Staged s;
  ASSERT_NO_FATAL_FAILURE(quadMesh(test::buildMesh(box),
    test::cubeEdgeCurves(box),
    6,
    MatchingMode::MaximumWeightOfMaximumCardinality,
    s));
  // The curves' polylines: their paths on the surface.
  const std::vector<std::vector<Eigen::Vector3d>> curves =
    s.Stage2.Features.paths(s.Stage2.Mesh.positions());
  // Nudge the free points off the faces' grids, so there is something to smooth.
  std::vector<Eigen::Vector3d> points = s.Quads.Points;
  const std::vector<PointConstraint> constraints = constraintsOf(s.Quads);
  for (size_t v = 0; v < points.size(); ++v)
  {
    if (constraints[v].Kind == PointConstraint::Free)
    {
      Eigen::Vector3d normal;
      int face = -1;
      points[v] =
        ontoCube(points[v] + 0.02 * Eigen::Vector3d(std::sin(3.0 * v), std::cos(5.0 * v), 0.0),
          face,
          normal);
    }
  }
  QuadMeshSmoothingReport report;
  ASSERT_TRUE(smoothQuadMesh(
    points, s.Quads.Quads, constraints, curves, ontoCube, {}, QuadMeshSmoothingOptions(), report)
                .ok());
  for (size_t v = 0; v < points.size(); ++v)
  {
    if (constraints[v].Kind >= 0)
    {
      EXPECT_EQ((points[v].array().abs() > 1.0 - 1e-12).count(), 2)
        << "off its edge: " << points[v].transpose();
    }
    EXPECT_NEAR(points[v].cwiseAbs().maxCoeff(), 1.0, 1e-12) << "off the cube";
  }
  QuadMesh smoothed = s.Quads;
  smoothed.Points = points;
  EXPECT_GT(cornerQuality(smoothed).second, 0.0);
  // The cube's squares come back to square grids.
  EXPECT_LT(cornerQuality(smoothed).first, 1.0);
}

TEST(SurfaceProjector, AgreesWithBruteForce)
{
  const test::MeshData box = test::cube(5);
  const SurfaceMesh mesh = test::buildMesh(box);
  const SurfaceProjector projector(mesh);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  for (int trial = 0; trial < 500; ++trial)
  {
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    const double best = distanceByEveryFace(mesh, p);
    int face;
    Eigen::Vector3d normal;
    const Eigen::Vector3d q = projector.closestPoint(p, face, normal);
    ASSERT_NEAR((q - p).norm(), best, 1e-12) << p.transpose();
    EXPECT_NEAR(q.cwiseAbs().maxCoeff(), 1.0, 1e-12); // on the cube
    EXPECT_NEAR(normal.norm(), 1.0, 1e-12);
  }
}

TEST(SurfaceProjector, QueryOrderListsEveryPointOnceNearTheNextOne)
{
  // Points in no order, some outside the surface's box: each listed once, points in one place
  // together and by index, and a point's successor mostly near it (cell by cell), where in the
  // points' own order it is anywhere in the box.
  const test::MeshData box = test::cube(5);
  const SurfaceMesh mesh = test::buildMesh(box);
  const SurfaceProjector projector(mesh);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::vector<Eigen::Vector3d> points(4000);
  for (Eigen::Vector3d& p : points)
  {
    p = Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random));
  }
  points[17] = points[3];
  const std::vector<int> order = projector.queryOrder(points);
  ASSERT_EQ(order.size(), points.size());
  std::vector<int> position(points.size(), -1);
  for (int i = 0; i < static_cast<int>(order.size()); ++i)
  {
    ASSERT_TRUE(order[i] >= 0 && order[i] < static_cast<int>(points.size()));
    ASSERT_EQ(position[order[i]], -1) << "listed twice: " << order[i];
    position[order[i]] = i;
  }
  EXPECT_EQ(position[17], position[3] + 1);
  const auto meanStep = [&](const auto& at)
  {
    double sum = 0.0;
    for (size_t i = 1; i < points.size(); ++i)
    {
      sum += (points[at(i)] - points[at(i - 1)]).norm();
    }
    return sum / static_cast<double>(points.size() - 1);
  };
  const double ordered = meanStep([&](size_t i) { return order[i]; });
  const double unordered = meanStep([&](size_t i) { return static_cast<int>(i); });
  EXPECT_LT(ordered, 0.25 * unordered) << ordered << " against " << unordered;
}

TEST(SurfaceProjector, ClosestPointNearFindsTheNearestPointFromAFaceNearby)
{
  // Points moved a little off the surface (as smoothing moves them), projected from the face the
  // unmoved point was on: the nearest point of the whole surface, on a sphere and on a cube (whose
  // edges send points to the face across). Most take the one-face test, the others the walk.
  for (const test::MeshData& shape : { test::icosphere(3), test::cube(5) })
  {
    const SurfaceMesh mesh = test::buildMesh(shape);
    const SurfaceProjector projector(mesh);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 2000; ++trial)
    {
      int face;
      Eigen::Vector3d normal;
      const Eigen::Vector3d on = projector.closestPoint(
        Eigen::Vector3d(unit(random), unit(random), unit(random)).normalized() * 1.5, face, normal);
      const Eigen::Vector3d p =
        on + 0.1 * Eigen::Vector3d(unit(random), unit(random), unit(random)) * (trial % 3 + 1) / 3;
      const double best = distanceByEveryFace(mesh, p);
      const Eigen::Vector3d q = projector.closestPointNear(p, face, normal);
      ASSERT_NEAR((q - p).norm(), best, 1e-12) << "trial " << trial << ": " << p.transpose();
      EXPECT_NEAR(normal.norm(), 1.0, 1e-12);
    }
  }
}

TEST(SurfaceProjector, ClosestPointNearLeavesAFaceThatAFoldReachesOver)
{
  // Two triangles folded nearly shut (8.5 degrees) along their shared edge: a point above the
  // first's inside, far from its edges against its height, is nearer the second, which reaches
  // over the first; the one-face answer must not be taken there.
  test::MeshData fold;
  fold.V.resize(4, 3);
  fold.V << 0, 0, 0, 0, 1, 0, 1, 0.5, 0, 1, 0.5, 0.15;
  fold.F.resize(2, 3);
  fold.F << 0, 1, 2, 1, 0, 3;
  const SurfaceMesh mesh = test::buildMesh(fold);
  const SurfaceProjector projector(mesh);
  const Eigen::Vector3d p(0.4, 0.5, 0.05);
  int face = 0;
  Eigen::Vector3d normal;
  const Eigen::Vector3d q = projector.closestPointNear(p, face, normal);
  EXPECT_EQ(face, 1);
  EXPECT_NEAR((q - p).norm(), distanceByEveryFace(mesh, p), 1e-12);
  EXPECT_LT((q - p).norm(), 0.02);
}

TEST(Polyline, ClosestPointNearStaysOnItsStretchOfAHairpin)
{
  // A hairpin: out along y = 0, back along y = 0.1. From (0.5, 0) toward (0.5, 0.08), nearer the
  // return leg, a slide of 0.08 stays on the outward leg (the return leg is 1 away along it); with
  // the whole line in reach it jumps across.
  const std::vector<Eigen::Vector3d> hairpin{
    { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0.1, 0 }, { 0, 0.1, 0 }
  };
  const Eigen::Vector3d from(0.5, 0, 0), target(0.5, 0.08, 0);
  const double reach = 4.0 * (target - from).norm();
  EXPECT_LT((closestPointOnPolylineNear(hairpin, from, target, reach) - from).norm(), 1e-15);
  EXPECT_LT((closestPointOnPolyline(hairpin, target) - Eigen::Vector3d(0.5, 0.1, 0)).norm(), 1e-15);
  // Near the bend the window reaches round it: from (0.95, 0) the return leg is 0.15 away.
  const Eigen::Vector3d nearBend(0.95, 0, 0), aboveIt(0.95, 0.09, 0);
  EXPECT_LT(
    (closestPointOnPolylineNear(hairpin, nearBend, aboveIt, 0.4) - Eigen::Vector3d(0.95, 0.1, 0))
      .norm(),
    1e-15);
  // A window that ends inside a segment stops there: the target's foot (0.9, 0) is 0.4 away.
  EXPECT_LT((closestPointOnPolylineNear(hairpin, from, Eigen::Vector3d(0.9, -0.1, 0), 0.25) -
              Eigen::Vector3d(0.75, 0, 0))
              .norm(),
    1e-15);
}

TEST(Polyline, ClosestPointNearWrapsRoundAClosedLoop)
{
  // The unit square as a closed loop (last point the first). From (0.1, 0), just after the
  // seam, the window reaches back over it onto the last side, x = 0.
  const std::vector<Eigen::Vector3d> square{
    { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 0 }
  };
  const Eigen::Vector3d q = closestPointOnPolylineNear(
    square, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(-0.1, 0.2, 0), 0.5);
  EXPECT_LT((q - Eigen::Vector3d(0, 0.2, 0)).norm(), 1e-15);
  // Not as far as the far side, x = 1, though the target is nearest it.
  const Eigen::Vector3d r = closestPointOnPolylineNear(
    square, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.9, 0.5, 0), 0.5);
  EXPECT_LT((r - Eigen::Vector3d(0.6, 0, 0)).norm(), 1e-15);
  EXPECT_LT(
    (closestPointOnPolyline(square, Eigen::Vector3d(0.9, 0.5, 0)) - Eigen::Vector3d(1, 0.5, 0))
      .norm(),
    1e-15);
}

TEST(Polyline, PointsAlongAStretchKeepTheirOrderRoundABend)
{
  // A hook: from (0, 0) down to (0, -0.2), across to (1, -0.2), up to (1, 1). The chord between
  // its ends leaves (0, 0) away from the first leg, so the curve's points closest to the chord's
  // first points are (0, 0) itself; spread by arc length (2.4 in all) they go round, evenly.
  const std::vector<Eigen::Vector3d> hook{
    { 0, 0, 0 }, { 0, -0.2, 0 }, { 1, -0.2, 0 }, { 1, 1, 0 }
  };
  const Eigen::Vector3d from(0, 0, 0), to(1, 1, 0);
  const auto at = [](double s)
  {
    return s <= 0.2
      ? Eigen::Vector3d(0, -s, 0)
      : (s <= 1.2 ? Eigen::Vector3d(s - 0.2, -0.2, 0) : Eigen::Vector3d(1, s - 1.4, 0));
  };
  for (int s = 1; s < 8; ++s)
  {
    const double t = s / 8.0;
    EXPECT_LT((pointAlongPolyline(hook, from, to, t) - at(2.4 * t)).norm(), 1e-15) << "t " << t;
  }
  for (const double t : { 0.125, 0.25 })
  {
    EXPECT_LT(
      (closestPointOnPolylineNear(hook, from, t * to, 4.0 * t * to.norm()) - from).norm(), 1e-15)
      << "t " << t;
  }
  // Backward, from a point inside a segment.
  EXPECT_LT(
    (pointAlongPolyline(hook, Eigen::Vector3d(0.5, -0.2, 0), from, 0.25) - at(0.525)).norm(),
    1e-15);
  // Round a closed loop the shorter way, over the seam: the unit square from (0.1, 0) back to
  // (0, 0.3) passes (0, 0).
  const std::vector<Eigen::Vector3d> square{
    { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 0 }
  };
  const Eigen::Vector3d a(0.1, 0, 0), b(0, 0.3, 0);
  EXPECT_LT((pointAlongPolyline(square, a, b, 0.25) - Eigen::Vector3d(0, 0, 0)).norm(), 1e-15);
  EXPECT_LT((pointAlongPolyline(square, a, b, 0.75) - Eigen::Vector3d(0, 0.2, 0)).norm(), 1e-15);
  EXPECT_LT((pointAlongPolyline(square, b, a, 0.75) - Eigen::Vector3d(0, 0, 0)).norm(), 1e-15);
}

TEST(QuadMeshStatistics, AFlatGridIsPerfect)
{
  // The 4 x 4 grid's squares as quads, measured against the grid's own triangles.
  const test::MeshData g = test::grid(4);
  const SurfaceMesh surface = test::buildMesh(g);
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < g.V.rows(); ++v)
  {
    points.push_back(g.V.row(v).transpose());
  }
  std::vector<std::array<int, 4>> quads;
  for (int j = 0; j < 4; ++j)
  {
    for (int i = 0; i < 4; ++i)
    {
      const int k = i + 5 * j;
      quads.push_back({ k, k + 1, k + 6, k + 5 });
    }
  }
  // The bottom edge as a curve, its points marked on it.
  std::vector<int> pointCurve(points.size(), -1);
  std::vector<std::vector<Eigen::Vector3d>> curves(1);
  for (int i = 0; i <= 4; ++i)
  {
    pointCurve[i] = 0;
    curves[0].push_back(points[i]);
  }
  QuadMeshStatistics s;
  quadMeshStatistics(points, quads, surface, pointCurve, curves, s);
  EXPECT_NEAR(s.MeanCornerDeviation, 0.0, 1e-9);
  EXPECT_NEAR(s.MaxCornerDeviation, 0.0, 1e-9);
  EXPECT_EQ(s.ExtraordinaryVertices, 0);
  EXPECT_EQ(s.IrregularBoundaryVertices, 4); // the corners, valence 2
  EXPECT_EQ(s.ValenceHistogram, (std::map<int, int>{ { 2, 4 }, { 3, 12 }, { 4, 9 } }));
  EXPECT_NEAR(s.HausdorffDistance, 0.0, 1e-12);
  EXPECT_NEAR(s.FeatureAlignmentError, 0.0, 1e-12);
  // Lifting the middle point shows in the Hausdorff distance and the corners.
  points[12].z() = 0.5;
  quadMeshStatistics(points, quads, surface, pointCurve, curves, s);
  EXPECT_NEAR(s.HausdorffDistance, 0.5, 1e-12);
  EXPECT_GT(s.MaxCornerDeviation, 10.0);
}

namespace
{
Eigen::Vector3d ontoPlane(const Eigen::Vector3d& p, int&, Eigen::Vector3d& normal)
{
  normal = Eigen::Vector3d::UnitZ();
  return Eigen::Vector3d(p.x(), p.y(), 0.0);
}

/// A square grid of unit quads in the plane z = 0 with `side` points a side, its border held.
struct FlatGrid
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<PointConstraint> Constraints;
  std::vector<std::array<int, 4>> Quads;

  explicit FlatGrid(int side)
  {
    for (int j = 0; j < side; ++j)
    {
      for (int i = 0; i < side; ++i)
      {
        this->Points.emplace_back(i, j, 0.0);
        PointConstraint c;
        c.Kind = (i == 0 || j == 0 || i == side - 1 || j == side - 1) ? PointConstraint::Fixed
                                                                      : PointConstraint::Free;
        this->Constraints.push_back(c);
        if (i + 1 < side && j + 1 < side)
        {
          const int a = j * side + i;
          this->Quads.push_back({ a, a + 1, a + side + 1, a + side });
        }
      }
    }
  }

  /// Smooths `points` (the grid's, moved) on the plane; expects success.
  QuadMeshSmoothingReport smooth(std::vector<Eigen::Vector3d>& points,
    const QuadMeshSmoothingOptions& options,
    const std::vector<std::vector<Eigen::Vector3d>>& curves = {},
    const std::vector<Eigen::Vector3d>& samples = {},
    const ProgressCallback& progress = {}) const
  {
    QuadMeshSmoothingReport report;
    EXPECT_TRUE(smoothQuadMesh(
      points, this->Quads, this->Constraints, curves, ontoPlane, samples, options, report, progress)
                  .ok());
    return report;
  }

  /// The points, every inner one moved `amplitude` along a direction of its own (a fixed
  /// pseudo-random sequence: golden-angle turns).
  std::vector<Eigen::Vector3d> shaken(double amplitude) const
  {
    std::vector<Eigen::Vector3d> moved = this->Points;
    for (size_t v = 0; v < moved.size(); ++v)
    {
      if (this->Constraints[v].Kind == PointConstraint::Free)
      {
        const double angle = 2.399963 * static_cast<double>(v);
        moved[v] += amplitude * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
      }
    }
    return moved;
  }
};

/// The worst corner's scaled Jacobian (against +z) over flat quads.
double worstGridCorner(const std::vector<std::array<int, 4>>& quads,
  const std::vector<Eigen::Vector3d>& points)
{
  double w = 1.0;
  for (const auto& q : quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      w = std::min(w, cornerScaledJacobian(points, q, c, Eigen::Vector3d::UnitZ()));
    }
  }
  return w;
}

/// The mean over the quads' corners of |corner angle - 90| in degrees.
double meanCornerDeviation(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads)
{
  double sum = 0.0;
  for (const auto& q : quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      const double angle =
        cornerAngle(points[q[c]], points[q[(c + 1) % 4]], points[q[(c + 3) % 4]]);
      sum += std::abs(angle * 180.0 / 3.14159265358979323846 - 90.0);
    }
  }
  return sum / (4.0 * static_cast<double>(quads.size()));
}

/// A flat grid of side - 1 by side - 1 rectangles whose columns crowd to the left (x = (side - 1)
/// t^2), its border fixed.
FlatGrid crowdedGrid(int side)
{
  FlatGrid grid(side);
  for (Eigen::Vector3d& p : grid.Points)
  {
    const double t = p.x() / (side - 1);
    p.x() = (side - 1) * t * t;
  }
  return grid;
}

} // namespace

TEST(QuadMeshSmoothing, UntanglesAFoldedFlatGrid)
{
  // A 4 x 4 grid of unit quads, the nine inner points pushed a unit length each: four quads fold
  // (the directional search alone left two of them folded). Untangling alone (no averaging
  // sweeps) must unfold every quad: on a flat region a point can go where its quads' corners are
  // all positive.
  const FlatGrid grid(5);
  std::vector<Eigen::Vector3d> points = grid.shaken(1.0);
  const auto folded = [&]()
  {
    int count = 0;
    for (const auto& q : grid.Quads)
    {
      bool positive = true;
      for (int c = 0; c < 4; ++c)
      {
        positive = positive && cornerScaledJacobian(points, q, c, Eigen::Vector3d::UnitZ()) > 0.0;
      }
      count += !positive;
    }
    return count;
  };
  ASSERT_EQ(folded(), 4);
  QuadMeshSmoothingOptions options;
  options.Iterations = 0;
  grid.smooth(points, options);
  EXPECT_EQ(folded(), 0);
}

TEST(QuadMeshSmoothing, BettersPoorQuadsAfterTheAveraging)
{
  // A 6 x 6 grid of unit quads, the inner points shaken so that quads are poor (worst corner's
  // scaled Jacobian below 0.3) but none folded. Untangling alone (no averaging or corner sweeps):
  // the last one puts the points of quads below PoorQuadJacobian at the Chebyshev centres of their
  // quads' corners, the first moves only those of quads below 0.05.
  const FlatGrid grid(7);
  const std::vector<Eigen::Vector3d> shaken = grid.shaken(0.4);
  const auto worst = [&](const std::vector<Eigen::Vector3d>& points)
  { return worstGridCorner(grid.Quads, points); };
  ASSERT_GT(worst(shaken), 0.05);
  ASSERT_LT(worst(shaken), 0.3);
  QuadMeshSmoothingOptions options;
  options.Iterations = 0;
  options.CornerSweeps = 0;
  std::vector<Eigen::Vector3d> points = shaken;
  grid.smooth(points, options);
  EXPECT_GT(worst(points), 0.3);
  options.PoorQuadJacobian = 0.05;
  points = shaken;
  grid.smooth(points, options);
  EXPECT_EQ(points, shaken);
}

TEST(QuadMeshSmoothing, RepairRaisesSliversAboveTheJacobianFloor)
{
  // A 4 x 4 grid of unit quads, its centre point pushed almost onto the diagonal of its top-right
  // quad: that quad is nearly a triangle, valid but a sliver (worst corner 0.01), none folded.
  // With no averaging, untangling or corner sweeps, only the repair's second region (the slivers
  // below JacobianFloor) can move it: it lifts the sliver above the floor; without the repair the
  // point stays.
  const FlatGrid grid(5);
  std::vector<Eigen::Vector3d> start = grid.Points;
  start[2 * 5 + 2] = Eigen::Vector3d(2.4975, 2.4975, 0.0);
  const auto worst = [&](const std::vector<Eigen::Vector3d>& points)
  { return worstGridCorner(grid.Quads, points); };
  QuadMeshSmoothingOptions options;
  ASSERT_GT(worst(start), 0.0);
  ASSERT_LT(worst(start), options.JacobianFloor);
  options.Iterations = 0;
  options.UntangleSweeps = 0;
  options.CornerSweeps = 0;
  std::vector<Eigen::Vector3d> points = start;
  grid.smooth(points, options);
  EXPECT_GE(worst(points), options.JacobianFloor);
  options.FoldRepairSweeps = 0;
  points = start;
  grid.smooth(points, options);
  EXPECT_EQ(points, start);
}

TEST(QuadMeshSmoothing, GivesTheSameResultOnAnyExecutor)
{
  // A 200 x 200 grid of quads on a bumpy height field (triangulated, projected onto by
  // SurfaceProjector), its middle row a curve, every 50th vertex of the surface lifted as a sample
  // beyond the coverage limit so that quads are pulled: large enough that every parallel loop (the
  // samples, the rectangles, the solves' products, the sweeps' blocks) splits into ranges. Three
  // threads taking the ranges backwards must give the serial result bit for bit.
  constexpr int side = 201, middle = 100;
  const auto height = [](double x, double y)
  { return 0.8 * std::sin(0.11 * x) * std::cos(0.07 * y); };
  test::MeshData field = test::grid(side - 1);
  for (Eigen::Index v = 0; v < field.V.rows(); ++v)
  {
    field.V(v, 2) = height(field.V(v, 0), field.V(v, 1));
  }
  const SurfaceMesh surface = test::buildMesh(field);
  const SurfaceProjector projector(surface);
  const SurfaceProjection project = [&](
                                      const Eigen::Vector3d& p, int& face, Eigen::Vector3d& normal)
  { return projector.closestPointNear(p, face, normal); };
  FlatGrid grid(side);
  std::vector<std::vector<Eigen::Vector3d>> curves(1);
  for (int i = 0; i < side; ++i)
  {
    const int v = middle * side + i;
    grid.Points[v].z() = height(i, middle);
    curves[0].push_back(grid.Points[v]);
    grid.Constraints[v].Kind =
      grid.Constraints[v].Kind == PointConstraint::Fixed ? PointConstraint::Fixed : 0;
  }
  std::vector<Eigen::Vector3d> samples;
  for (Eigen::Index v = 0; v < field.V.rows(); ++v)
  {
    samples.emplace_back(
      field.V.row(v).transpose() + (v % 50 == 0 ? 0.4 : 0.0) * Eigen::Vector3d::UnitZ());
  }
  QuadMeshSmoothingOptions options;
  options.Iterations = 6;
  options.MaxSurfaceDistance = 0.3;
  std::vector<Eigen::Vector3d> start = grid.shaken(0.3);
  for (size_t v = 0; v < start.size(); ++v)
  {
    start[v].z() =
      grid.Constraints[v].Kind == 0 ? start[v].z() : height(start[v].x(), start[v].y());
  }
  const auto smoothed = [&](const ParallelExecutor& executor, QuadMeshSmoothingReport& report)
  {
    std::vector<Eigen::Vector3d> points = start;
    QuadMeshSmoothingOptions run = options;
    run.Parallel = executor;
    EXPECT_TRUE(
      smoothQuadMesh(points, grid.Quads, grid.Constraints, curves, project, samples, run, report)
        .ok());
    return points;
  };
  std::atomic<int> ranges{ 0 };
  const ParallelExecutor threeThreads = test::threeThreadsBackwards(ranges);
  QuadMeshSmoothingReport serialReport, threadedReport;
  const std::vector<Eigen::Vector3d> serial = smoothed({}, serialReport);
  const std::vector<Eigen::Vector3d> threaded = smoothed(threeThreads, threadedReport);
  EXPECT_GT(ranges.load(), 0);
  ASSERT_EQ(serial.size(), threaded.size());
  int differing = 0;
  for (size_t v = 0; v < serial.size(); ++v)
  {
    differing += serial[v] != threaded[v];
  }
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(serialReport.Iterations, threadedReport.Iterations);
  EXPECT_EQ(serialReport.CornerSweeps, threadedReport.CornerSweeps);
  EXPECT_EQ(serialReport.RejectedMoves, threadedReport.RejectedMoves);
  EXPECT_EQ(serialReport.MeanMove, threadedReport.MeanMove);
  EXPECT_EQ(serialReport.LastMove, threadedReport.LastMove);
  EXPECT_NE(serial, start); // it smoothed
}

TEST(QuadMeshSmoothing, OneSolvedSweepReachesTheAveragingsFixedPoint)
{
  // A 12 x 12 grid of unit quads, the inner points shaken: local averaging needs many sweeps to
  // straighten it, the solved sweep gets next to the regular grid (the fixed point of averaging
  // with that border) at once. Plain averaging only: the rectangles fitted to the shaken quads
  // are the ones the solve heads for, not the grid's squares.
  const FlatGrid grid(13);
  const auto error = [&](int solveInterval)
  {
    std::vector<Eigen::Vector3d> moved = grid.shaken(0.2);
    QuadMeshSmoothingOptions options;
    options.Iterations = 1;
    options.UntangleSweeps = 0;
    options.SolveInterval = solveInterval;
    options.RectangleWeight = 0.0;
    options.SolveTolerance = 1e-3;
    grid.smooth(moved, options);
    double worst = 0.0;
    for (size_t v = 0; v < moved.size(); ++v)
    {
      worst = std::max(worst, (moved[v] - grid.Points[v]).norm());
    }
    return worst;
  };
  // The solve stops at a relative residual of 1e-3; the points were shaken by 0.2.
  const double solved = error(1), local = error(0);
  std::cout << "largest distance from the regular grid after one sweep: solved " << solved
            << ", local " << local << "\n";
  EXPECT_LT(solved, 0.01);
  EXPECT_LT(solved, 0.1 * local);
}

namespace
{
/// The sum of the squared distances between the corresponding corners of two quads.
double squaredDistance(const std::array<Eigen::Vector3d, 4>& a,
  const std::array<Eigen::Vector3d, 4>& b)
{
  double sum = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    sum += (a[c] - b[c]).squaredNorm();
  }
  return sum;
}
} // namespace

TEST(NearestRectangle, KeepsARectangleAndSquaresAParallelogram)
{
  // A 3 x 1 rectangle turned 30 degrees in a tilted plane is its own nearest rectangle.
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 2.0, 2.0).normalized();
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  const double turn = 30.0 * 3.14159265358979323846 / 180.0;
  const Eigen::Vector3d u = std::cos(turn) * t1 + std::sin(turn) * t2, v = n.cross(u);
  const Eigen::Vector3d origin(0.5, -1.0, 2.0);
  const std::array<Eigen::Vector3d, 4> rectangle = {
    origin, origin + 3.0 * u, origin + 3.0 * u + v, origin + v
  };
  const std::array<Eigen::Vector3d, 4> same = nearestRectangle(rectangle, n);
  for (int c = 0; c < 4; ++c)
  {
    EXPECT_LT((same[c] - rectangle[c]).norm(), 1e-12) << "corner " << c;
  }
  // A parallelogram sheared by 0.5 (corners of 63 and 117 degrees): the fit has right corners,
  // the same centroid, and no rectangle near it (turned, or with other sides) is closer.
  const std::array<Eigen::Vector3d, 4> sheared = {
    origin, origin + 2.0 * u, origin + 2.5 * u + v, origin + 0.5 * u + v
  };
  const std::array<Eigen::Vector3d, 4> fit = nearestRectangle(sheared, n);
  const auto residual = [&](const std::array<Eigen::Vector3d, 4>& r)
  { return squaredDistance(r, sheared); };
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), fitCentroid = Eigen::Vector3d::Zero();
  for (int c = 0; c < 4; ++c)
  {
    const Eigen::Vector3d a = fit[(c + 1) % 4] - fit[c], b = fit[(c + 3) % 4] - fit[c];
    EXPECT_LT(std::abs(a.normalized().dot(b.normalized())), 1e-12) << "corner " << c;
    EXPECT_GT(a.cross(b).dot(n), 0.0) << "corner " << c << " turns the other way";
    centroid += sheared[c] / 4.0;
    fitCentroid += fit[c] / 4.0;
  }
  EXPECT_LT((centroid - fitCentroid).norm(), 1e-12);
  const Eigen::Vector3d side1 = (fit[1] - fit[0]) / 2.0, side2 = (fit[3] - fit[0]) / 2.0;
  for (const double delta : { -0.01, 0.01 })
  {
    // Turned by delta radians about n, and each half-side lengthened by delta.
    const Eigen::Vector3d turned1 = std::cos(delta) * side1 + std::sin(delta) * n.cross(side1);
    const Eigen::Vector3d turned2 = std::cos(delta) * side2 + std::sin(delta) * n.cross(side2);
    const Eigen::Vector3d longer1 = side1 * (1.0 + delta / side1.norm());
    const Eigen::Vector3d longer2 = side2 * (1.0 + delta / side2.norm());
    const auto around = [&](const Eigen::Vector3d& s1, const Eigen::Vector3d& s2)
    {
      return std::array<Eigen::Vector3d, 4>{
        centroid - s1 - s2, centroid + s1 - s2, centroid + s1 + s2, centroid - s1 + s2
      };
    };
    EXPECT_GT(residual(around(turned1, turned2)), residual(fit));
    EXPECT_GT(residual(around(longer1, side2)), residual(fit));
    EXPECT_GT(residual(around(side1, longer2)), residual(fit));
  }
}

TEST(NearestRectangle, NoRectangleInItsPlaneIsNearerToARandomQuad)
{
  // Random non-planar quads against a scan of every rectangle orientation in the plane normal to
  // the quad's own normal (for a given orientation the best half-sides are the corners'
  // projections, a linear least-squares problem).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  const std::array<Eigen::Vector2d, 4> u = {
    Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1)
  };
  for (int trial = 0; trial < 100; ++trial)
  {
    std::array<Eigen::Vector3d, 4> quad;
    for (int c = 0; c < 4; ++c)
    {
      quad[c] = Eigen::Vector3d(
        (1.0 + jitter(random)) * u[c].x(), 0.5 * u[c].y() + jitter(random), jitter(random));
    }
    const Eigen::Vector3d n = (quad[2] - quad[0]).cross(quad[3] - quad[1]).normalized();
    const Eigen::Vector3d center = (quad[0] + quad[1] + quad[2] + quad[3]) / 4.0;
    const auto residual = [&](const std::array<Eigen::Vector3d, 4>& r)
    { return squaredDistance(r, quad); };
    const std::array<Eigen::Vector3d, 4> fit = nearestRectangle(quad, n);
    const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    double best = std::numeric_limits<double>::infinity();
    for (int step = 0; step < 3600; ++step)
    {
      const double theta = step * 3.14159265358979323846 / 3600.0;
      const Eigen::Vector3d r = std::cos(theta) * t1 + std::sin(theta) * t2, s = n.cross(r);
      double a = 0.0, b = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        a += u[c].x() * (quad[c] - center).dot(r) / 4.0;
        b += u[c].y() * (quad[c] - center).dot(s) / 4.0;
      }
      std::array<Eigen::Vector3d, 4> rectangle;
      for (int c = 0; c < 4; ++c)
      {
        rectangle[c] = center + u[c].x() * a * r + u[c].y() * b * s;
      }
      best = std::min(best, residual(rectangle));
    }
    EXPECT_LE(residual(fit), best + 1e-12) << "trial " << trial;
    EXPECT_GE(residual(fit), best - 1e-4) << "trial " << trial; // the scan's step is 0.05 degrees
    EXPECT_GT((fit[1] - fit[0]).cross(fit[3] - fit[0]).dot(n), 0.0) << "trial " << trial;
  }
}

TEST(TangentPlaneSystem, ReachesTheMinimumOfItsEnergyOnASphere)
{
  // A 7 x 7 grid of quads on a sphere of radius 3 (a band of latitudes and longitudes), its points
  // shaken along the surface, the border held: the solve must put every inner point in its tangent
  // plane where the energy (edges weighted 1 - w, the fitted quads' distances from their rectangle
  // shapes weighted w) has no slope along that plane. On a sphere the points' tangent frames are
  // turned against each other, so a wrong (say transposed) block of the matrix shows; one quad is
  // left unfitted.
  const int side = 8;
  std::vector<Eigen::Vector3d> points, normals;
  std::vector<int> unknown;
  int unknowns = 0;
  for (int j = 0; j < side; ++j)
  {
    for (int i = 0; i < side; ++i)
    {
      const int v = j * side + i;
      const double theta = 0.25 * i + 0.05 * std::sin(1.7 * v);
      const double phi = 0.5 + 0.2 * j + 0.04 * std::cos(2.3 * v);
      normals.emplace_back(
        std::cos(theta) * std::sin(phi), std::sin(theta) * std::sin(phi), std::cos(phi));
      points.push_back(3.0 * normals.back());
      const bool border = i == 0 || j == 0 || i == side - 1 || j == side - 1;
      unknown.push_back(border ? -1 : unknowns++);
    }
  }
  std::vector<std::array<int, 4>> quads;
  std::vector<std::vector<int>> neighbors(points.size());
  for (int j = 0; j < side; ++j)
  {
    for (int i = 0; i < side; ++i)
    {
      const int v = j * side + i;
      if (i + 1 < side)
      {
        neighbors[v].push_back(v + 1);
        neighbors[v + 1].push_back(v);
      }
      if (j + 1 < side)
      {
        neighbors[v].push_back(v + side);
        neighbors[v + side].push_back(v);
      }
      if (i + 1 < side && j + 1 < side)
      {
        quads.push_back({ v, v + 1, v + side + 1, v + side });
      }
    }
  }
  RectangleShapes rectangles;
  for (const auto& q : quads)
  {
    const std::array<Eigen::Vector3d, 4> corners = {
      points[q[0]], points[q[1]], points[q[2]], points[q[3]]
    };
    const auto fit = nearestRectangle(
      corners, (corners[2] - corners[0]).cross(corners[3] - corners[1]).normalized());
    const Eigen::Vector3d centroid = quadCentroid(points, q);
    rectangles.Offsets.push_back(
      { fit[0] - centroid, fit[1] - centroid, fit[2] - centroid, fit[3] - centroid });
    rectangles.Fitted.push_back(1);
  }
  rectangles.Fitted[17] = 0;
  const double w = 0.7;
  const auto energy = [&](const std::vector<Eigen::Vector3d>& p)
  {
    double e = 0.0;
    for (size_t v = 0; v < p.size(); ++v)
    {
      for (int u : neighbors[v])
      {
        e += 0.5 * (1.0 - w) * (p[v] - p[u]).squaredNorm(); // each edge seen from both ends
      }
    }
    for (size_t q = 0; q < quads.size(); ++q)
    {
      for (int c = 0; rectangles.Fitted[q] && c < 4; ++c)
      {
        e +=
          w * (p[quads[q][c]] - quadCentroid(p, quads[q]) - rectangles.Offsets[q][c]).squaredNorm();
      }
    }
    return e;
  };
  // The largest slope of the energy along the inner points' tangent planes.
  const auto steepest = [&](std::vector<Eigen::Vector3d> p)
  {
    double largest = 0.0;
    const double h = 1e-4;
    for (size_t v = 0; v < p.size(); ++v)
    {
      if (unknown[v] < 0)
      {
        continue;
      }
      // Two tangents of the sphere at v, whatever the solve's frames.
      const Eigen::Vector3d east =
        Eigen::Vector3d(-normals[v].y(), normals[v].x(), 0.0).normalized();
      for (const Eigen::Vector3d& t : { east, Eigen::Vector3d(normals[v].cross(east)) })
      {
        const Eigen::Vector3d at = p[v];
        p[v] = at + h * t;
        const double forward = energy(p);
        p[v] = at - h * t;
        const double backward = energy(p);
        p[v] = at;
        largest = std::max(largest, std::abs(forward - backward) / (2.0 * h));
      }
    }
    return largest;
  };
  TangentPlaneSystem system(neighbors, quads, unknown, unknowns);
  std::vector<Eigen::Vector3d> target;
  ASSERT_TRUE(system.solve(points, normals, rectangles, w, 1e-8, target));
  for (size_t v = 0; v < points.size(); ++v)
  {
    EXPECT_LT(std::abs((target[v] - points[v]).dot(normals[v])), 1e-12) << "off its plane: " << v;
    if (unknown[v] < 0)
    {
      EXPECT_EQ(target[v], points[v]) << "held point " << v << " moved";
    }
  }
  const double before = steepest(points), after = steepest(target);
  std::cout << "steepest slope of the energy: before " << before << ", after " << after << "\n";
  EXPECT_LT(after, 1e-6 * before);
}

TEST(QuadMeshSmoothing, RectanglesKeepTheCornersSquareWhereAveragingEvensTheEdges)
{
  // A 10 x 10 flat grid of rectangles whose columns crowd to the left (x = 10 t^2), its border
  // fixed: plain averaging evens the inner columns out and bends them (slanted corners where they
  // meet the crowded rows at the border), the pull toward each quad's nearest rectangle keeps
  // them straight. All start from the grid shaken; no corner sweeps (they square what is left).
  const FlatGrid grid = crowdedGrid(11);
  const auto deviation = [&](double weight)
  {
    std::vector<Eigen::Vector3d> points = grid.shaken(0.1);
    QuadMeshSmoothingOptions options;
    options.Iterations = 200;
    options.RectangleWeight = weight;
    options.CornerSweeps = 0;
    // The crowded column's quads are 1:10 and shaken thinner: held at their edge ratio, they
    // would slow the approach this measures.
    options.MinEdgeRatio = 0.0;
    grid.smooth(points, options);
    double sum = 0.0;
    for (const auto& q : grid.Quads)
    {
      for (int c = 0; c < 4; ++c)
      {
        const double sine = cornerScaledJacobian(points, q, c, Eigen::Vector3d::UnitZ());
        EXPECT_GT(sine, 0.0);
        sum += 90.0 - std::asin(std::min(1.0, sine)) * 180.0 / 3.14159265358979323846;
      }
    }
    return sum / (4.0 * grid.Quads.size());
  };
  const double averaged = deviation(0.0), squared = deviation(0.8), rectangles = deviation(1.0);
  std::cout << "mean corner deviation: averaging " << averaged << ", weight 0.8 " << squared
            << ", rectangles only " << rectangles << " degrees\n";
  EXPECT_GT(averaged, 5.0);
  EXPECT_LT(squared, 0.7 * averaged);
  // The grid itself is the fixed point of the rectangles alone (the only one: straight lines
  // between the border's points); the size compensation weighs the narrow columns up to 4 times
  // the wide ones, which slows the approach (0.46 degrees left after 200 sweeps without it, 0.50
  // with it).
  EXPECT_LT(rectangles, 0.6);
}

TEST(QuadMeshSmoothing, SizeCompensationKeepsSmallQuadsSquare)
{
  // A flat grid whose rows and columns crowd toward one corner (quads from 0.01 to 1.8 times the
  // mean area), shaken, its border fixed: with every quad's pull alike the averaging squares the
  // large quads at the small ones' expense; weighted by the mean area over their own, the small
  // quads come out squarer.
  const int side = 11;
  FlatGrid grid(side);
  for (auto& p : grid.Points)
  {
    const double s = p.x() / (side - 1), t = p.y() / (side - 1);
    p.x() = (side - 1) * s * s;
    p.y() = (side - 1) * t * t;
  }
  const auto smallQuadsDeviation = [&](double compensation)
  {
    std::vector<Eigen::Vector3d> points = grid.shaken(0.05);
    QuadMeshSmoothingOptions options;
    options.SizeCompensation = compensation;
    options.CornerSweeps = 0; // the averaging's own doing
    grid.smooth(points, options);
    double sum = 0.0;
    int count = 0;
    for (const auto& q : grid.Quads)
    {
      if (grid.Points[q[2]].x() > 1.5 || grid.Points[q[2]].y() > 1.5)
      {
        continue; // the small quads only: the 3 x 3 nearest the crowded corner
      }
      for (int c = 0; c < 4; ++c)
      {
        const double sine = cornerScaledJacobian(points, q, c, Eigen::Vector3d::UnitZ());
        sum += 90.0 - std::asin(std::clamp(sine, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
        ++count;
      }
    }
    return sum / count;
  };
  const double alike = smallQuadsDeviation(0.0), compensated = smallQuadsDeviation(0.75);
  std::cout << "small quads' mean corner deviation: alike " << alike << ", compensated "
            << compensated << " degrees\n";
  EXPECT_LT(compensated, 0.8 * alike);
  QuadMeshSmoothingOptions wrong;
  wrong.SizeCompensation = 3.0;
  std::vector<Eigen::Vector3d> points = grid.Points;
  QuadMeshSmoothingReport report;
  EXPECT_FALSE(
    smoothQuadMesh(points, grid.Quads, grid.Constraints, {}, ontoPlane, {}, wrong, report).ok());
}

TEST(QuadMeshSmoothing, StopsOnceTheMeanMoveIsBelowTheTolerance)
{
  // A shaken flat grid settles: with a tolerance the sweeps stop at the end of the first cycle
  // (a solved sweep and the local one after it) whose mean move is below it, well before the
  // limit and near where all sweeps take the points; without one they go on to the limit.
  const FlatGrid grid(11);
  const auto smoothed = [&](double tolerance, std::vector<Eigen::Vector3d>& points)
  {
    points = grid.shaken(0.3);
    QuadMeshSmoothingOptions options;
    options.Iterations = 200;
    options.Tolerance = tolerance;
    return grid.smooth(points, options);
  };
  std::vector<Eigen::Vector3d> early, late;
  const QuadMeshSmoothingReport converged = smoothed(1e-3, early), all = smoothed(0.0, late);
  double apart = 0.0;
  for (size_t v = 0; v < early.size(); ++v)
  {
    apart = std::max(apart, (early[v] - late[v]).norm());
  }
  std::cout << "sweeps: " << converged.Iterations << " to a mean move of " << converged.MeanMove
            << " edges, " << apart << " from where " << all.Iterations << " take the points\n";
  EXPECT_GT(converged.Iterations, 2);
  EXPECT_LT(converged.Iterations, 100);
  EXPECT_EQ(converged.Iterations % QuadMeshSmoothingOptions().SolveInterval, 0);
  EXPECT_LT(converged.MeanMove, 1e-3);
  EXPECT_LT(apart, 0.02);
  EXPECT_EQ(all.Iterations, 200);
}

TEST(QuadMeshSmoothing, CornerSweepsSquareWhatTheAveragingLeaves)
{
  // The 10 x 10 grid whose columns crowd to the left (x = 10 t^2), border fixed, shaken and
  // averaged plainly (rectangle weight 0, no corner sweeps): slanted corners. Corner sweeps alone
  // from there (no averaging, no untangling) must take the mean corner deviation below a tenth
  // (10.9 -> 0.69 degrees; 2.2 when they minimised the squared differences rather than the
  // smoothed absolute ones), fold nothing and bring no quad to a worst corner below min(0.3, its
  // own). The grid itself, all right angles, they leave as it is.
  const FlatGrid grid = crowdedGrid(11);
  const auto worstCorners = [&](const std::vector<Eigen::Vector3d>& points)
  {
    std::vector<double> worst;
    for (const auto& q : grid.Quads)
    {
      worst.push_back(worstCornerAgainst(points, q, Eigen::Vector3d::UnitZ()));
    }
    return worst;
  };
  const auto deviation = [&](const std::vector<Eigen::Vector3d>& points)
  { return meanCornerDeviation(points, grid.Quads); };
  std::vector<Eigen::Vector3d> points = grid.shaken(0.1);
  QuadMeshSmoothingOptions options;
  options.Iterations = 200;
  options.RectangleWeight = 0.0;
  options.CornerSweeps = 0;
  grid.smooth(points, options);
  const double averaged = deviation(points);
  const std::vector<double> before = worstCorners(points);
  options.Iterations = 0;
  options.UntangleSweeps = 0;
  options.CornerSweeps = 20;
  const QuadMeshSmoothingReport report = grid.smooth(points, options);
  const double swept = deviation(points);
  std::cout << "mean corner deviation: averaged " << averaged << ", then " << report.CornerSweeps
            << " corner sweeps " << swept << " degrees\n";
  EXPECT_GT(averaged, 5.0);
  EXPECT_LT(swept, 0.1 * averaged);
  const std::vector<double> after = worstCorners(points);
  for (size_t q = 0; q < after.size(); ++q)
  {
    EXPECT_GE(after[q], std::min(0.3, before[q])) << "quad " << q;
  }
  std::vector<Eigen::Vector3d> rectangles = grid.Points;
  EXPECT_EQ(grid.smooth(rectangles, options).CornerSweeps, 1); // nothing to move
  EXPECT_EQ(rectangles, grid.Points);
}

TEST(QuadMeshSmoothing, CornerSweepsSlideCurvePointsAlongTheirCurve)
{
  // The grid whose columns crowd to the left, but its bottom row evenly spaced: the quads above
  // it are slanted. Corner sweeps alone (no averaging, no untangling) square them better when
  // the bottom row's inner points lie on a curve along it (y = 0), and slide under the columns,
  // than when they are held; and those points stay on the curve.
  const int side = 11;
  FlatGrid grid = crowdedGrid(side);
  for (int i = 0; i < side; ++i)
  {
    grid.Points[i].x() = i;
  }
  const std::vector<std::vector<Eigen::Vector3d>> curves = { { Eigen::Vector3d(0, 0, 0),
    Eigen::Vector3d(side - 1, 0, 0) } };
  const double start = meanCornerDeviation(grid.Points, grid.Quads);
  const auto swept = [&](bool onCurve)
  {
    FlatGrid g = grid;
    for (int i = 1; i < side - 1; ++i)
    {
      g.Constraints[i].Kind = onCurve ? 0 : PointConstraint::Fixed;
    }
    std::vector<Eigen::Vector3d> points = g.Points;
    QuadMeshSmoothingOptions options;
    options.Iterations = 0;
    options.UntangleSweeps = 0;
    options.CornerSweeps = 50;
    g.smooth(points, options, curves);
    for (int i = 1; i < side - 1; ++i)
    {
      EXPECT_EQ(points[i].y(), 0.0) << "curve point " << i << " left its curve";
    }
    return meanCornerDeviation(points, g.Quads);
  };
  const double held = swept(false), sliding = swept(true);
  std::cout << "mean corner deviation: start " << start
            << ", corner sweeps with the bottom row held " << held << ", sliding " << sliding
            << " degrees\n";
  EXPECT_LT(held, start);
  EXPECT_LT(sliding, 0.5 * held);
}

TEST(QuadMeshSmoothing, ProgressGoesOnFromWherePhasesEnd)
{
  // The shaken grid converges long before 200 sweeps: the progress never goes back, ends at 1,
  // and reports the ends of the first untangling (5 %), of the averaging (65 %) and of the last
  // untangling (70 %) however early they stop, the averaging's sweeps (each 0.6 / 200) and the
  // corner sweeps (each 0.3 / 20) in between.
  const FlatGrid grid(11);
  std::vector<Eigen::Vector3d> points = grid.shaken(0.3);
  QuadMeshSmoothingOptions options;
  options.Iterations = 200;
  options.Tolerance = 1e-3;
  std::vector<double> reported;
  const QuadMeshSmoothingReport report = grid.smooth(points,
    options,
    {},
    {},
    [&](double done)
    {
      reported.push_back(done);
      return true;
    });
  ASSERT_LT(report.Iterations, 100);
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  const auto averaging = std::find(reported.begin(), reported.end(), 0.05) + 1;
  ASSERT_LT(averaging + report.Iterations, reported.end());
  for (int sweep = 0; sweep < report.Iterations; ++sweep)
  {
    EXPECT_DOUBLE_EQ(averaging[sweep], 0.05 + 0.6 * (sweep + 1) / 200.0);
  }
  EXPECT_DOUBLE_EQ(averaging[report.Iterations], 0.65);
  // Last the corner sweeps, then their end again.
  ASSERT_GE(report.CornerSweeps, 1);
  const auto corners = reported.end() - (report.CornerSweeps + 1);
  ASSERT_GT(corners, averaging + report.Iterations);
  EXPECT_DOUBLE_EQ(corners[-1], 0.7);
  for (int sweep = 0; sweep < report.CornerSweeps; ++sweep)
  {
    EXPECT_DOUBLE_EQ(corners[sweep], 0.7 + 0.3 * (sweep + 1) / options.CornerSweeps);
  }
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
}

TEST(QuadMeshSmoothing, CurvePointsSlideUnderTheColumnsOfRectangles)
{
  // A 10 x 10 flat grid whose columns crowd to the left (x = 10 (0.7 t + 0.3 t^2)) but whose bottom
  // row, a curve along y = 0, starts evenly spaced, the rest of the border held: with the
  // rectangle pull the curve points slide under the held top row's columns; plain averaging along
  // the curve keeps them even (and bends the columns).
  const int side = 11;
  FlatGrid grid(side);
  const auto crowded = [&](int i)
  {
    const double t = static_cast<double>(i) / (side - 1);
    return (side - 1) * (0.7 * t + 0.3 * t * t);
  };
  for (int j = 0; j < side; ++j)
  {
    for (int i = 0; i < side; ++i)
    {
      grid.Points[j * side + i].x() = j == 0 ? i : crowded(i);
      if (j == 0 && i > 0 && i < side - 1)
      {
        grid.Constraints[i].Kind = 0; // on the curve
      }
    }
  }
  const std::vector<std::vector<Eigen::Vector3d>> curves = { { Eigen::Vector3d(0, 0, 0),
    Eigen::Vector3d(side - 1, 0, 0) } };
  const auto offColumns = [&](double weight)
  {
    std::vector<Eigen::Vector3d> points = grid.Points;
    QuadMeshSmoothingOptions options;
    options.RectangleWeight = weight;
    options.CornerSweeps = 0; // the averaging's own doing
    options.Iterations = 300;
    options.Tolerance = 0.0; // all the way: the rectangles alone line up slowly
    grid.smooth(points, options, curves);
    double largest = 0.0;
    for (int i = 1; i < side - 1; ++i)
    {
      EXPECT_EQ(points[i].y(), 0.0) << "curve point " << i << " left its curve";
      largest = std::max(largest, std::abs(points[i].x() - crowded(i))); // the top row's, held
    }
    return largest;
  };
  const double averaged = offColumns(0.0), rectangles = offColumns(0.8), only = offColumns(1.0);
  std::cout << "curve points off the columns above them: averaging " << averaged
            << ", with rectangles " << rectangles << ", rectangles only " << only << "\n";
  EXPECT_GT(averaged, 0.5);
  // The default weight compromises with even edges; the rectangles alone line the points up.
  EXPECT_LT(rectangles, 0.8 * averaged);
  EXPECT_LT(only, 0.1);
}

TEST(QuadMeshSmoothing, CurvePointsSlideOntoATipOfTheirCurve)
{
  // An 8 x 8 flat grid whose bottom row lies on a curve with a spike, (0, 0) -> (1, -1.5) ->
  // (8, 0), the rest of the border held: the spike's tip, between the held corner and the first
  // curve point, is 0.71 from the quads. The pull toward it slides that curve point along the
  // curve until the tip is within the limit (pulled across the curve, as a free point is, it
  // stayed 0.13 away, held back by the averaging along the curve; so did mech-holes-shark's
  // boundary spike, 1.24 % of the diagonal from the quads).
  const int side = 9;
  FlatGrid grid(side);
  const Eigen::Vector3d tip(1.0, -1.5, 0.0);
  const std::vector<std::vector<Eigen::Vector3d>> curves = {
    { Eigen::Vector3d(0, 0, 0), tip, Eigen::Vector3d(side - 1, 0, 0) }
  };
  for (int i = 1; i < side - 1; ++i)
  {
    grid.Points[i] = closestPointOnPolyline(curves[0], grid.Points[i]);
    grid.Constraints[i].Kind = 0;
  }
  const auto tipDistance = [&](const std::vector<Eigen::Vector3d>& points)
  {
    std::vector<int> quad;
    std::vector<double> distance;
    EXPECT_TRUE(nearestQuads(points, grid.Quads, { tip }, quad, &distance).ok());
    return distance[0];
  };
  std::vector<Eigen::Vector3d> points = grid.Points;
  QuadMeshSmoothingOptions options;
  options.MaxSurfaceDistance = 0.1;
  grid.smooth(points, options, curves, { tip });
  const double before = tipDistance(grid.Points), after = tipDistance(points);
  std::cout << "the tip from the quads: " << before << " before smoothing, " << after << " after\n";
  EXPECT_GT(before, 0.7);
  EXPECT_LE(after, options.MaxSurfaceDistance);
  for (int i = 1; i < side - 1; ++i)
  {
    EXPECT_LT((closestPointOnPolyline(curves[0], points[i]) - points[i]).norm(), 1e-12)
      << "curve point " << i << " left its curve";
  }
}

TEST(QuadMeshSmoothing, KeepsTheCubesCornersCovered)
{
  // A cube with a site at each face centre: every base triangle covers a corner, which the quads
  // cut. Averaging rounds the cube towards a sphere, leaving its corners far from the quads; the
  // surface-distance limit keeps every vertex of the cube within the limit, or within what stage 3
  // left, of the quads, and the pull towards far vertices brings the quads nearer. The corner
  // sweeps, which have no pull, keep the limit too.
  const test::MeshData box = test::cube(8);
  Staged s;
  ASSERT_NO_FATAL_FAILURE(quadMesh(test::buildMesh(box),
    test::octahedralSites(box.V),
    4,
    MatchingMode::MaximumWeightOfMaximumCardinality,
    s));
  std::vector<Eigen::Vector3d> samples(box.V.rows());
  for (Eigen::Index v = 0; v < box.V.rows(); ++v)
  {
    samples[v] = box.V.row(v).transpose();
  }
  const auto farthest = [&](const std::vector<Eigen::Vector3d>& points)
  {
    std::vector<int> quad;
    std::vector<double> distance;
    EXPECT_TRUE(nearestQuads(points, s.Quads.Quads, samples, quad, &distance).ok());
    return *std::max_element(distance.begin(), distance.end());
  };
  const auto smoothed = [&](double limit, int cornerSweeps)
  {
    std::vector<Eigen::Vector3d> points = s.Quads.Points;
    QuadMeshSmoothingOptions options;
    options.MaxSurfaceDistance = limit;
    options.CornerSweeps = cornerSweeps;
    QuadMeshSmoothingReport report;
    EXPECT_TRUE(smoothQuadMesh(
      points, s.Quads.Quads, constraintsOf(s.Quads), {}, ontoCube, samples, options, report)
                  .ok());
    return farthest(points);
  };
  constexpr double limit = 0.05;
  const double before = farthest(s.Quads.Points), free = smoothed(0.0, 0),
               limited = smoothed(limit, 0), squared = smoothed(limit, 20);
  std::cout << "farthest cube vertex from the quads: stage 3 " << before << ", averaged freely "
            << free << ", with the limit " << limited << ", and corner sweeps " << squared << "\n";
  EXPECT_LE(limited, std::max(before, limit) + 1e-9);
  EXPECT_LT(limited, 0.5 * before); // the pull brings the quads nearer than stage 3 left them
  EXPECT_GT(free, before);
  EXPECT_LE(squared, std::max(limited, limit) + 1e-9);
}

TEST(QuadMeshSmoothing, AveragingKeepsQuadsAboveTheJacobianFloor)
{
  // A 12 x 12 grid of unit quads whose bottom border points are bunched to the left (x = 12 t^4):
  // the averaging (no untangling or corner sweeps, every sweep run) thins some quads there, and
  // without a floor three end below both 0.3 and where they started. With JacobianFloor 0.3 no
  // move brings a quad below the floor, or lower still where it started below it.
  const int side = 13;
  const FlatGrid grid(side);
  std::vector<Eigen::Vector3d> start = grid.Points;
  for (int i = 0; i < side; ++i)
  {
    start[i].x() = (side - 1) * std::pow(static_cast<double>(i) / (side - 1), 4.0);
  }
  const auto worstCorner =
    [](const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& q)
  {
    double w = 1.0;
    for (int c = 0; c < 4; ++c)
    {
      w = std::min(w, cornerScaledJacobian(points, q, c, Eigen::Vector3d::UnitZ()));
    }
    return w;
  };
  const auto belowFloor = [&](double jacobianFloor, double threshold)
  {
    QuadMeshSmoothingOptions options;
    options.Iterations = 5;
    options.Tolerance = 0.0;
    options.UntangleSweeps = 0;
    options.CornerSweeps = 0;
    options.JacobianFloor = jacobianFloor;
    std::vector<Eigen::Vector3d> points = start;
    grid.smooth(points, options);
    int count = 0;
    for (const auto& q : grid.Quads)
    {
      count += worstCorner(points, q) < std::min(threshold, worstCorner(start, q)) - 1e-12;
    }
    return count;
  };
  EXPECT_EQ(belowFloor(0.3, 0.3), 0);
  EXPECT_GT(belowFloor(0.0, 0.3), 0);
}

TEST(QuadMeshRefinement, SplitsTheCubesTemplatesIntoTheFinerOnes)
{
  // Templates nest: the cube's mesh at resolution 2, every quad split into 3 x 3, has the counts
  // and the valences of its mesh at resolution 6; the new points on the cube's edges stay on them.
  const test::MeshData box = test::cube(8);
  Staged coarse, fine;
  ASSERT_NO_FATAL_FAILURE(quadMesh(test::buildMesh(box),
    test::cubeEdgeCurves(box),
    2,
    MatchingMode::MaximumWeightOfMaximumCardinality,
    coarse));
  ASSERT_NO_FATAL_FAILURE(quadMesh(test::buildMesh(box),
    test::cubeEdgeCurves(box),
    6,
    MatchingMode::MaximumWeightOfMaximumCardinality,
    fine));
  const std::vector<std::vector<Eigen::Vector3d>> curves =
    coarse.Stage2.Features.paths(coarse.Stage2.Mesh.positions());
  const std::vector<PointConstraint> constraints = constraintsOf(coarse.Quads);
  RefinedQuadMesh split;
  ASSERT_TRUE(
    refineQuadMesh(coarse.Quads.Points, coarse.Quads.Quads, constraints, curves, ontoCube, 3, split)
      .ok());
  ASSERT_EQ(split.Quads.size(), fine.Quads.Quads.size());
  ASSERT_EQ(split.Points.size(), fine.Quads.Points.size());
  const auto valences = [](size_t points, const std::vector<std::array<int, 4>>& quads)
  {
    std::vector<int> valence(points, 0);
    for (const auto& q : quads)
    {
      for (int v : q)
      {
        ++valence[v];
      }
    }
    std::map<int, int> histogram;
    for (int d : valence)
    {
      ++histogram[d];
    }
    return histogram;
  };
  EXPECT_EQ(valences(split.Points.size(), split.Quads),
    valences(fine.Quads.Points.size(), fine.Quads.Quads));
  // Closed and consistently oriented: every directed edge once, its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& q : split.Quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      ++directed[{ q[c], q[(c + 1) % 4] }];
    }
  }
  for (const auto& [edge, count] : directed)
  {
    ASSERT_EQ(count, 1);
    ASSERT_EQ(directed.count({ edge.second, edge.first }), 1u);
  }
  int onEdges = 0;
  for (size_t v = 0; v < split.Points.size(); ++v)
  {
    if (v < coarse.Quads.Points.size())
    {
      EXPECT_EQ(split.Points[v], coarse.Quads.Points[v]) << "coarse points stay";
      EXPECT_EQ(split.Constraints[v].Kind, constraints[v].Kind);
      continue;
    }
    EXPECT_NEAR(split.Points[v].cwiseAbs().maxCoeff(), 1.0, 1e-12) << "off the cube";
    const bool onCubeEdge = (split.Points[v].array().abs() > 1.0 - 1e-12).count() >= 2;
    EXPECT_EQ(split.Constraints[v].Kind >= 0, onCubeEdge) << split.Points[v].transpose();
    onEdges += split.Constraints[v].Kind >= 0;
    // Its parent quad's bilinear map puts it there (before the projection, here a no-op inside
    // a face).
    EXPECT_GE(split.ParentQuad[v], 0);
  }
  EXPECT_EQ(onEdges, 12 * 2 * 2); // 12 edges of the cube, 2 quad edges each, 2 new points each
  QuadMesh smoothable = fine.Quads;
  smoothable.Points = split.Points;
  smoothable.Quads = split.Quads;
  EXPECT_GT(cornerQuality(smoothable).second, 0.0) << "no corner folded";
  EXPECT_LT(cornerQuality(smoothable).first, 1.0) << "the cube's faces split into square grids";

  // k = 1 is the mesh itself; k = 0 and a constraint naming no polyline are errors.
  ASSERT_TRUE(
    refineQuadMesh(coarse.Quads.Points, coarse.Quads.Quads, constraints, curves, ontoCube, 1, split)
      .ok());
  EXPECT_EQ(split.Points, coarse.Quads.Points);
  EXPECT_EQ(split.Quads, coarse.Quads.Quads);
  EXPECT_FALSE(
    refineQuadMesh(coarse.Quads.Points, coarse.Quads.Quads, constraints, curves, ontoCube, 0, split)
      .ok());
  EXPECT_FALSE(
    refineQuadMesh(coarse.Quads.Points, coarse.Quads.Quads, constraints, {}, ontoCube, 2, split)
      .ok());
}
