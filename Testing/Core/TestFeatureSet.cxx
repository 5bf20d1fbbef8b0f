#include "FeatureSet.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>

using namespace tqm;

namespace
{
class FeatureSetTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Sphere = test::icosphere(3);
    this->Mesh = test::buildMesh(this->Sphere);
  }
  int near(double x, double y, double z) const
  {
    return test::nearestVertex(this->Sphere.V, Eigen::RowVector3d(x, y, z).normalized());
  }
  /// Four well-separated sites.
  FeatureInput fourSites() const
  {
    return { { near(1, 0, 0), near(-1, 0, 0), near(0, 1, 0), near(0, -1, 0) }, {} };
  }
  Status build(const FeatureInput& input)
  {
    return buildFeatureSet(this->Mesh, input, this->Features);
  }
  void expectError(const FeatureInput& input, const std::string& fragment)
  {
    const Status st = this->build(input);
    ASSERT_FALSE(st.ok()) << "expected an error containing: " << fragment;
    EXPECT_NE(st.message().find(fragment), std::string::npos) << st.message();
  }

  test::MeshData Sphere;
  SurfaceMesh Mesh;
  FeatureSet Features;
};
} // namespace

TEST_F(FeatureSetTest, AcceptsValidSitesAndJoinsCurvePoints)
{
  FeatureInput input = this->fourSites();
  input.Curves = { { near(0, 0.2, 1), near(0.3, 0.3, 1), near(0.6, 0, 1) } };
  ASSERT_TRUE(this->build(input).ok());
  ASSERT_EQ(this->Features.size(), 5);
  const Feature& curve = this->Features.Features[4];
  EXPECT_EQ(curve.Kind, FeatureKind::Curve);
  EXPECT_EQ(curve.Vertices.front(), input.Curves[0].front());
  EXPECT_EQ(curve.Vertices.back(), input.Curves[0].back());
  for (size_t i = 1; i < curve.Vertices.size(); ++i)
  {
    EXPECT_GE(this->Mesh.findEdge(curve.Vertices[i - 1], curve.Vertices[i]), 0);
  }
  EXPECT_EQ(this->Features.VertexFeature[input.Sites[2]], 2);
}

TEST_F(FeatureSetTest, CutsClosedCurvesIntoThreeSegments)
{
  FeatureInput input = this->fourSites();
  const int a = near(0.5, 0, 1), b = near(0, 0.5, 1), c = near(-0.5, 0, 1), d = near(0, -0.5, 1);
  input.Curves = { { a, b, c, d, a } };
  ASSERT_TRUE(this->build(input).ok());
  ASSERT_EQ(this->Features.size(), 7);
  for (int k = 4; k < 7; ++k)
  {
    EXPECT_EQ(this->Features.Features[k].SegmentCount, 3);
    const int next = 4 + (k - 4 + 1) % 3;
    EXPECT_EQ(
      this->Features.Features[k].Vertices.back(), this->Features.Features[next].Vertices.front());
  }
}

TEST_F(FeatureSetTest, RejectsOutOfRangeIds)
{
  FeatureInput input = this->fourSites();
  input.Sites[3] = this->Mesh.vertexCount();
  this->expectError(input, "site 3: vertex id 642 is out of range");
  input = this->fourSites();
  input.Curves = { { 0, -1 } };
  this->expectError(input, "curve 0, point 1: vertex id -1 is out of range");
}

TEST_F(FeatureSetTest, RejectsTwoSitesOnOneVertex)
{
  FeatureInput input = this->fourSites();
  input.Sites.push_back(input.Sites[1]);
  this->expectError(input, "sites 1 and 4 are both at vertex");
}

TEST_F(FeatureSetTest, CutsACurveAtASiteOnIt)
{
  // The curve gets an end at the site, which goes: that vertex is a base vertex all the same.
  FeatureInput input = this->fourSites();
  input.Curves = { { near(0, -0.3, 1), near(0, 0.3, 1) } };
  ASSERT_TRUE(this->build(input).ok());
  const std::vector<int> path = this->Features.Features[4].Vertices;
  ASSERT_GE(path.size(), 3u);
  const int middle = path[path.size() / 2];
  input.Sites.push_back(middle);
  ASSERT_TRUE(this->build(input).ok());
  ASSERT_EQ(this->Features.siteCount(), 4);
  ASSERT_EQ(this->Features.size(), 6);
  const Feature& first = this->Features.Features[4];
  const Feature& second = this->Features.Features[5];
  EXPECT_EQ(first.Vertices.front(), path.front());
  EXPECT_EQ(first.Vertices.back(), middle);
  EXPECT_EQ(second.Vertices.front(), middle);
  EXPECT_EQ(second.Vertices.back(), path.back());
  EXPECT_EQ(first.Vertices.size() + second.Vertices.size(), path.size() + 1);
  EXPECT_EQ(this->Features.describe(5), "curve 0 (segment 2 of 2)");
  const std::string notes = [&]()
  {
    std::string all;
    for (const std::string& note : this->Features.Notes)
    {
      all += note + "\n";
    }
    return all;
  }();
  EXPECT_NE(notes.find("site 4 (vertex " + std::to_string(middle) +
              ") lies on curve 0: the curve has an end there instead"),
    std::string::npos)
    << notes;
  EXPECT_NE(notes.find("curve 0 crosses or touches other curves or sites away from its ends: cut "
                       "there, at 1 vertex"),
    std::string::npos)
    << notes;
  // A site at a curve's end goes too, the curve unchanged.
  input.Sites.back() = path.back();
  ASSERT_TRUE(this->build(input).ok());
  EXPECT_EQ(this->Features.siteCount(), 4);
  EXPECT_EQ(this->Features.Features[4].Vertices, path);
}

TEST_F(FeatureSetTest, CutsCrossingCurvesWhereTheyCross)
{
  // Edge paths cross only at a common vertex; both curves are cut there into two, and meet at
  // their ends only.
  FeatureInput input = this->fourSites();
  input.Curves = { { near(-0.4, 0, 1), near(0.4, 0, 1) }, { near(0, -0.4, 1), near(0, 0.4, 1) } };
  ASSERT_TRUE(this->build(input).ok());
  ASSERT_EQ(this->Features.curveCount(), 4);
  const int crossing = this->Features.Features[4].Vertices.back();
  for (int i = 4; i < 8; ++i)
  {
    const Feature& f = this->Features.Features[i];
    EXPECT_EQ(f.SegmentCount, 2) << i;
    EXPECT_TRUE(f.Vertices.front() == crossing || f.Vertices.back() == crossing) << i;
    for (size_t k = 1; k + 1 < f.Vertices.size(); ++k)
    {
      EXPECT_EQ(this->Features.VertexFeature[f.Vertices[k]], i) << i;
    }
  }
  EXPECT_EQ(this->Features.Features[4].Source, 0);
  EXPECT_EQ(this->Features.Features[6].Source, 1);
}

TEST_F(FeatureSetTest, RejectsCurvesAlongACommonEdge)
{
  FeatureInput input = this->fourSites();
  const int a = near(-0.4, 0, 1), b = near(0.4, 0, 1);
  input.Curves = { { a, b }, { b, near(0, 0, 1), near(0, 0.4, 1) } };
  this->expectError(input, "curve 0 and curve 1 both run along the edge from vertex");
}

TEST_F(FeatureSetTest, AcceptsCurvesSharingAnEndpoint)
{
  FeatureInput input = this->fourSites();
  const int corner = near(0, 0, 1);
  input.Curves = { { corner, near(0.5, 0, 1) }, { corner, near(0, 0.5, 1) } };
  ASSERT_TRUE(this->build(input).ok());
  EXPECT_EQ(this->Features.size(), 6);
}

TEST_F(FeatureSetTest, RejectsSelfIntersectingCurves)
{
  FeatureInput input = this->fourSites();
  input.Curves = { { near(-0.4, 0, 1), near(0.4, 0, 1), near(0, 0.4, 1), near(0, -0.4, 1) } };
  this->expectError(input, "curve 0 intersects itself at vertex");
}

TEST_F(FeatureSetTest, RejectsDegenerateCurves)
{
  FeatureInput input = this->fourSites();
  input.Curves = { { 5, 5, 5 } };
  this->expectError(input, "curve 0 has fewer than two distinct points");
}

TEST_F(FeatureSetTest, RejectsFewerThanFourFeatures)
{
  FeatureInput input = this->fourSites();
  input.Sites.pop_back();
  this->expectError(input, "only 3 features (3 sites, 0 curve segments); at least 4 are needed");
}

TEST(FeatureSetBoundary, BoundaryLoopsBecomeAtLeastThreeSegments)
{
  const SurfaceMesh mesh = test::buildMesh(test::grid(6));
  FeatureSet features;
  FeatureInput input{ { 8 + 7, 8 + 7 * 4 }, {} }; // two interior sites
  ASSERT_TRUE(buildFeatureSet(mesh, input, features).ok());
  ASSERT_EQ(features.size(), 5);
  int covered = 0;
  for (int k = 2; k < 5; ++k)
  {
    EXPECT_EQ(features.Features[k].Kind, FeatureKind::Boundary);
    covered += static_cast<int>(features.Features[k].Vertices.size()) - 1;
  }
  EXPECT_EQ(covered, 24); // every boundary edge exactly once
}

TEST(FeatureSetBoundary, SitesOnTheBoundaryCutTheLoop)
{
  const SurfaceMesh mesh = test::buildMesh(test::grid(6));
  FeatureSet features;
  // Corners 0 and 48 on the boundary, two interior sites.
  FeatureInput input{ { 0, 8 + 7, 48, 8 + 7 * 4 }, {} };
  ASSERT_TRUE(buildFeatureSet(mesh, input, features).ok());
  EXPECT_EQ(features.siteCount(), 2);
  std::vector<int> ends;
  for (const Feature& f : features.Features)
  {
    if (f.Kind == FeatureKind::Boundary)
    {
      ends.push_back(f.Vertices.front());
    }
  }
  EXPECT_GE(ends.size(), 3u);
  EXPECT_NE(std::find(ends.begin(), ends.end(), 0), ends.end());
  EXPECT_NE(std::find(ends.begin(), ends.end(), 48), ends.end());
}

TEST(FeatureSetBoundary, CurvesTouchingTheBoundaryAreCutThere)
{
  const SurfaceMesh mesh = test::buildMesh(test::grid(6));
  FeatureSet features;
  // A curve from interior vertex 9 down to boundary vertex 3 and back up to 11: 3 is an inner curve
  // vertex.
  FeatureInput input{ { 8, 12, 36, 40 }, { { 9, 10, 3, 11 } } };
  ASSERT_TRUE(buildFeatureSet(mesh, input, features).ok());
  int curveSegments = 0;
  for (const Feature& f : features.Features)
  {
    curveSegments += f.Kind == FeatureKind::Curve;
  }
  EXPECT_EQ(curveSegments, 2);
}

TEST(FeatureSetComponents, EveryComponentNeedsAFeature)
{
  // Two disjoint spheres, sites only on the first.
  const test::MeshData sphere = test::icosphere(1);
  const int nv = static_cast<int>(sphere.V.rows()), nf = static_cast<int>(sphere.F.rows());
  test::MeshData pair;
  pair.V.resize(2 * nv, 3);
  pair.V << sphere.V, sphere.V.rowwise() + Eigen::RowVector3d(5, 0, 0);
  pair.F.resize(2 * nf, 3);
  pair.F << sphere.F, sphere.F.array() + nv;
  const SurfaceMesh mesh = test::buildMesh(pair);
  FeatureSet features;
  const Status st = buildFeatureSet(mesh, FeatureInput{ { 0, 1, 2, 3 }, {} }, features);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("connected component 1"), std::string::npos) << st.message();
  EXPECT_TRUE(buildFeatureSet(mesh, FeatureInput{ { 0, 1, 2, nv + 3 }, {} }, features).ok());
}

TEST(FeatureSetBoundary, ACurveAlongTheBoundaryStillLeavesThreeSegmentsOnTheLoop)
{
  // A 3 x 3 grid: the curve 4 -> 0 -> 1 follows the boundary around corner 0, where the loop
  // starts.
  const SurfaceMesh mesh = test::buildMesh(test::grid(3));
  FeatureSet features;
  ASSERT_TRUE(buildFeatureSet(mesh, FeatureInput{ { 5, 10 }, { { 4, 0, 1 } } }, features).ok());
  int boundarySegments = 0;
  for (const Feature& f : features.Features)
  {
    boundarySegments += f.Kind == FeatureKind::Boundary;
  }
  EXPECT_GE(boundarySegments, 2);
}

namespace
{
/// Vertex (i, j) of test::grid(20), and its vertices along a row, a column or a diagonal.
int gridVertex(int i, int j)
{
  return i + 21 * j;
}
std::vector<int> gridLine(int i0, int j0, int i1, int j1)
{
  return test::gridLine(20, i0, j0, i1, j1);
}

/// Features meet at segment ends only, and no two segments join the same two ends.
void expectMeetingAtEndsOnly(const FeatureSet& features)
{
  std::map<int, std::pair<int, int>> inside, ends; // vertex -> (count, feature)
  std::set<std::pair<int, int>> joined;
  for (int i = 0; i < features.size(); ++i)
  {
    const std::vector<int>& path = features.Features[i].Vertices;
    for (size_t k = 0; k < path.size(); ++k)
    {
      auto& entry =
        (k == 0 || k + 1 == path.size()) && path.size() > 1 ? ends[path[k]] : inside[path[k]];
      ++entry.first;
      entry.second = i;
    }
    if (path.size() > 1)
    {
      EXPECT_TRUE(joined.insert(std::minmax(path.front(), path.back())).second)
        << features.describe(i) << " joins the same ends as another segment";
    }
  }
  for (const auto& [v, entry] : inside)
  {
    EXPECT_EQ(entry.first, 1) << "vertex " << v << " is inside more than one feature";
    EXPECT_EQ(ends.count(v), 0u) << "vertex " << v << " is inside "
                                 << features.describe(entry.second) << " and ends another";
  }
}

/// The curve segments of curve `source`, in order.
std::vector<std::vector<int>> segmentsOf(const FeatureSet& features, int source)
{
  std::vector<std::vector<int>> segments;
  for (const Feature& f : features.Features)
  {
    if (f.Kind == FeatureKind::Curve && f.Source == source)
    {
      segments.push_back(f.Vertices);
    }
  }
  return segments;
}
} // namespace

TEST(FeatureSetCrossings, CutsAtJunctionsCrossingsOfClosedCurvesAndDoubleCrossings)
{
  const SurfaceMesh mesh = test::buildMesh(test::grid(20));
  FeatureSet features;
  // A curve ending inside another (a T-junction): the other is cut there, the first left whole.
  ASSERT_TRUE(buildFeatureSet(
    mesh, FeatureInput{ {}, { gridLine(2, 10, 18, 10), gridLine(6, 4, 6, 10) } }, features)
                .ok());
  EXPECT_EQ(segmentsOf(features, 0),
    (std::vector<std::vector<int>>{ gridLine(2, 10, 6, 10), gridLine(6, 10, 18, 10) }));
  EXPECT_EQ(segmentsOf(features, 1), (std::vector<std::vector<int>>{ gridLine(6, 4, 6, 10) }));
  expectMeetingAtEndsOnly(features);
  // A row through a closed loop: the loop's 3 segments cut again where the row crosses it, the row
  // cut into 3.
  const std::vector<int> loop = {
    gridVertex(4, 4), gridVertex(16, 4), gridVertex(16, 16), gridVertex(4, 16), gridVertex(4, 4)
  };
  ASSERT_TRUE(
    buildFeatureSet(mesh, FeatureInput{ {}, { loop, gridLine(2, 10, 18, 10) } }, features).ok());
  EXPECT_EQ(segmentsOf(features, 0).size(), 5u);
  EXPECT_EQ(segmentsOf(features, 1).size(), 3u);
  expectMeetingAtEndsOnly(features);
  // A curve crossing another twice: the two pieces between the crossings join the same two ends,
  // and the later is cut at its middle (no double edge of T).
  const std::vector<int> arch = {
    gridVertex(5, 5), gridVertex(5, 12), gridVertex(12, 12), gridVertex(12, 5)
  };
  ASSERT_TRUE(
    buildFeatureSet(mesh, FeatureInput{ {}, { gridLine(2, 8, 18, 8), arch } }, features).ok());
  EXPECT_EQ(segmentsOf(features, 0).size(), 3u);
  EXPECT_EQ(segmentsOf(features, 1).size(), 4u);
  expectMeetingAtEndsOnly(features);
}

TEST(FeatureSetBoundary, CutsACurveAlongTheBoundaryAtASiteOnIt)
{
  // Site 2 at vertex 0 cuts the boundary loop there, and the curve 4-0-1 along the boundary too.
  const SurfaceMesh mesh = test::buildMesh(test::grid(3));
  FeatureSet features;
  ASSERT_TRUE(buildFeatureSet(mesh, FeatureInput{ { 5, 10, 0 }, { { 4, 0, 1 } } }, features).ok());
  std::vector<std::vector<int>> curves;
  for (const Feature& f : features.Features)
  {
    if (f.Kind == FeatureKind::Curve)
    {
      curves.push_back(f.Vertices);
    }
  }
  EXPECT_EQ(curves, (std::vector<std::vector<int>>{ { 4, 0 }, { 0, 1 } }));
}

TEST(FeatureSetBoundary, RejectsHolesTouchingAtAVertex)
{
  // Two triangles joined only at vertex 0.
  test::MeshData bowtie;
  bowtie.V.resize(5, 3);
  bowtie.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0;
  bowtie.F.resize(2, 3);
  bowtie.F << 0, 1, 2, 0, 3, 4;
  const SurfaceMesh mesh = test::buildMesh(bowtie);
  FeatureSet features;
  const Status st = buildFeatureSet(mesh, FeatureInput(), features);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("vertex 0"), std::string::npos) << st.message();
}
