#include "CurveJunctions.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace tqm;

namespace
{
/// Grid vertex (i, j) of test::grid(20).
int at(int i, int j)
{
  return i + 21 * j;
}

/// The grid's vertices from (i0, j0) to (i1, j1) along a row or a column.
std::vector<int> straight(int i0, int j0, int i1, int j1)
{
  return test::gridLine(20, i0, j0, i1, j1);
}

class CurveJunctions : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Mesh = test::buildMesh(test::grid(20));
    // A crease along row 10; one ending 2 edges below its middle (a junction the detector
    // stopped short of); one ending 2 below it but 1 from its end (two ends close together);
    // one ending 4 below it (beyond three of its mean edges, 3.4).
    this->Input.Curves = { straight(2, 10, 18, 10),
      straight(10, 2, 10, 8),
      straight(17, 18, 17, 12),
      straight(5, 18, 5, 14) };
  }

  SurfaceMesh Mesh;
  FeatureInput Input;
};
} // namespace

TEST_F(CurveJunctions, JoinsAnEndThatStopsShortOfACurve)
{
  const std::vector<std::vector<int>> before = this->Input.Curves;
  std::vector<std::string> notes;
  joinCurveEnds(this->Mesh, this->Input, notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(
    notes[0].find("vertex " + std::to_string(at(10, 8)) + ", 2 from curve 0"), std::string::npos)
    << notes[0];
  // Curve 0 is cut at the vertex above the end, its second part appended, then the join.
  const auto& curves = this->Input.Curves;
  ASSERT_EQ(curves.size(), 6u);
  EXPECT_EQ(curves[0], straight(2, 10, 10, 10));
  EXPECT_EQ(curves[1], before[1]);
  EXPECT_EQ(curves[2], before[2]);
  EXPECT_EQ(curves[3], before[3]);
  EXPECT_EQ(curves[4], straight(10, 10, 18, 10));
  EXPECT_EQ(curves[5], straight(10, 8, 10, 10));
  // A valid feature set, the junction an end of three segments, the notes kept.
  FeatureSet features;
  ASSERT_TRUE(buildFeatureSet(this->Mesh, this->Input, features).ok());
  int ends = 0;
  for (const Feature& f : features.Features)
  {
    ends += f.Vertices.front() == at(10, 10) || f.Vertices.back() == at(10, 10);
  }
  EXPECT_EQ(ends, 3);
  this->Input.Notes = notes;
  ASSERT_TRUE(buildFeatureSet(this->Mesh, this->Input, features).ok());
  ASSERT_FALSE(features.Notes.empty());
  EXPECT_EQ(features.Notes.front(), notes[0]);
  // Joining again finds nothing more to join: every end meets its curve or is too far.
  std::vector<std::string> again;
  const std::vector<std::vector<int>> joined = this->Input.Curves;
  joinCurveEnds(this->Mesh, this->Input, again);
  EXPECT_TRUE(again.empty());
  EXPECT_EQ(this->Input.Curves, joined);
}

TEST_F(CurveJunctions, NeverRunsThroughASite)
{
  // A site right above the end: the nearest way round reaches curve 0 at (11, 10), 2.41 away,
  // whose shorter part (7) is less than four times that: no join.
  this->Input.Sites = { at(10, 9) };
  const std::vector<std::vector<int>> before = this->Input.Curves;
  std::vector<std::string> notes;
  joinCurveEnds(this->Mesh, this->Input, notes);
  EXPECT_TRUE(notes.empty());
  EXPECT_EQ(this->Input.Curves, before);
}

TEST_F(CurveJunctions, LeavesAnEndAtACrossingAsItIs)
{
  // A curve ending where two others cross meets both already: no join (none along either's edge,
  // which buildFeatureSet would refuse), and the feature set cuts both there, the crossing an end
  // of five segments.
  this->Input.Curves = {
    straight(2, 10, 18, 10), straight(14, 4, 14, 16), straight(18, 14, 14, 10)
  };
  const std::vector<std::vector<int>> before = this->Input.Curves;
  std::vector<std::string> notes;
  joinCurveEnds(this->Mesh, this->Input, notes);
  EXPECT_TRUE(notes.empty()) << notes.front();
  EXPECT_EQ(this->Input.Curves, before);
  FeatureSet features;
  const Status st = buildFeatureSet(this->Mesh, this->Input, features);
  ASSERT_TRUE(st.ok()) << st.message();
  int ends = 0;
  for (const Feature& f : features.Features)
  {
    ends += f.Vertices.front() == at(14, 10) || f.Vertices.back() == at(14, 10);
  }
  EXPECT_EQ(ends, 5);
}

TEST_F(CurveJunctions, LeavesBadCurvesForTheFeatureSetToReport)
{
  this->Input.Curves.push_back({ at(3, 3), 21 * 21 + 5 });
  const std::vector<std::vector<int>> before = this->Input.Curves;
  std::vector<std::string> notes;
  joinCurveEnds(this->Mesh, this->Input, notes);
  EXPECT_TRUE(notes.empty());
  EXPECT_EQ(this->Input.Curves, before);
  FeatureSet features;
  EXPECT_FALSE(buildFeatureSet(this->Mesh, this->Input, features).ok());
}
