// Collapsing folded quads: an inverted quad of free points goes, its diagonal's ends merged; the
// mesh stays conforming, oriented, of the same Euler characteristic, with no inverted quad; held
// points neither move nor go (a free end merges into a held one), a quad whose diagonals join held
// points stays; collapsing and smoothing again repeat while folds are left that collapse.
#include "FoldedQuadCollapse.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <set>

namespace
{
/// A grid of unit quads in the plane z = 0 with one quad made a dart (reflex, inverted, at one
/// corner), the quads around it not inverted.
struct DartGrid
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 4>> Quads;
  std::vector<tqm::PointConstraint> Constraints;
  int Dart = -1; ///< the inverted quad
};

/// A `columns` x `rows` grid of unit quads in the plane z = 0, point (i, j) numbered
/// i + (columns + 1) j, its boundary fixed, row `curveRow`'s inner points on curve 0 (none if -1),
/// the others free; the quad from (i, j) to (i + 1, j + 1) a dart, its point (i + 1, j + 1)
/// pushed to (i + 0.3, j + 0.3), inside the triangle of its other three (`mirrored`: its point
/// (i, j + 1) pushed to (i + 0.7, j + 0.3)).
DartGrid unitGridWithDart(int columns,
  int rows,
  int curveRow,
  int i0,
  int j0,
  bool mirrored = false)
{
  DartGrid g;
  const auto at = [&](int i, int j) { return i + (columns + 1) * j; };
  for (int j = 0; j <= rows; ++j)
  {
    for (int i = 0; i <= columns; ++i)
    {
      g.Points.emplace_back(i, j, 0.0);
      tqm::PointConstraint c;
      c.Kind = (i == 0 || j == 0 || i == columns || j == rows) ? tqm::PointConstraint::Fixed
        : j == curveRow                                        ? 0
                                                               : tqm::PointConstraint::Free;
      g.Constraints.push_back(c);
    }
  }
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      if (i == i0 && j == j0)
      {
        g.Dart = static_cast<int>(g.Quads.size());
      }
      g.Quads.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) });
    }
  }
  if (mirrored)
  {
    g.Points[at(i0, j0 + 1)] = Eigen::Vector3d(i0 + 0.7, j0 + 0.3, 0.0);
  }
  else
  {
    g.Points[at(i0 + 1, j0 + 1)] = Eigen::Vector3d(i0 + 0.3, j0 + 0.3, 0.0);
  }
  return g;
}

/// A 4 x 4 grid, point (i, j) numbered i + 5 j, its boundary fixed, the rest free; point (2, 2)
/// pushed to (1.3, 1.3): quad (1, 1)-(2, 2) is the dart.
DartGrid dartGrid()
{
  return unitGridWithDart(4, 4, -1, 1, 1);
}

/// Onto the plane z = 0.
Eigen::Vector3d ontoPlane(const Eigen::Vector3d& p, int& face, Eigen::Vector3d& normal)
{
  face = 0;
  normal = Eigen::Vector3d::UnitZ();
  return { p.x(), p.y(), 0.0 };
}

/// Whether point v of the grid went in the collapse.
bool went(const tqm::CollapsedQuadMesh& result, int v)
{
  return std::find(result.PointOrigin.begin(), result.PointOrigin.end(), v) ==
    result.PointOrigin.end();
}

/// One quad of the grid collapsed, the mesh still an oriented disk, and the points `held` where
/// they were, constrained as they were.
void expectCollapsedKeeping(const DartGrid& g,
  const tqm::CollapsedQuadMesh& result,
  std::initializer_list<int> held)
{
  ASSERT_EQ(result.Collapsed, 1);
  bool oriented = false;
  EXPECT_EQ(tqm::test::quadMeshEulerCharacteristic(
              static_cast<int>(result.Points.size()), result.Quads, oriented),
    1);
  EXPECT_TRUE(oriented);
  for (int v : held)
  {
    const auto it = std::find(result.PointOrigin.begin(), result.PointOrigin.end(), v);
    ASSERT_NE(it, result.PointOrigin.end()) << "point " << v << " went";
    const size_t k = static_cast<size_t>(it - result.PointOrigin.begin());
    EXPECT_EQ(result.Points[k], g.Points[v]);
    EXPECT_EQ(result.Constraints[k].Kind, g.Constraints[v].Kind);
  }
}
} // namespace

TEST(FoldedQuadCollapse, CollapsesADartOfFreePoints)
{
  const DartGrid g = dartGrid();
  ASSERT_EQ(tqm::invertedQuadCount(g.Points, g.Quads), 1);
  tqm::CollapsedQuadMesh result;
  tqm::collapseInvertedQuads(g.Points, g.Quads, g.Constraints, ontoPlane, result);
  ASSERT_EQ(result.Points.size(), g.Points.size() - 1);
  ASSERT_EQ(result.Quads.size(), g.Quads.size() - 1);
  ASSERT_EQ(result.Constraints.size(), result.Points.size());
  expectCollapsedKeeping(g, result, {});
  EXPECT_EQ(tqm::invertedQuadCount(result.Points, result.Quads), 0);
  // Every point is the one it came from (the merged one excepted: it may be placed anew), every
  // quad the one it came from with the merged end renamed; the dart is gone.
  int moved = 0;
  for (size_t v = 0; v < result.Points.size(); ++v)
  {
    const int from = result.PointOrigin[v];
    EXPECT_EQ(result.Constraints[v].Kind, g.Constraints[from].Kind);
    if (result.Points[v] != g.Points[from])
    {
      ++moved;
      EXPECT_EQ(g.Constraints[from].Kind, tqm::PointConstraint::Free);
    }
  }
  EXPECT_LE(moved, 1);
  for (size_t q = 0; q < result.Quads.size(); ++q)
  {
    EXPECT_NE(result.QuadOrigin[q], g.Dart);
    int renamed = 0;
    for (int c = 0; c < 4; ++c)
    {
      renamed += result.PointOrigin[result.Quads[q][c]] != g.Quads[result.QuadOrigin[q]][c];
    }
    EXPECT_LE(renamed, 1) << "quad " << q;
  }
}

TEST(FoldedQuadCollapse, KeepsHeldPointsAndQuadsThatAreNotInverted)
{
  // Nothing inverted: the same mesh.
  DartGrid g = dartGrid();
  const std::vector<Eigen::Vector3d> folded = g.Points;
  g.Points[12] = Eigen::Vector3d(2.0, 2.0, 0.0);
  tqm::CollapsedQuadMesh result;
  tqm::collapseInvertedQuads(g.Points, g.Quads, g.Constraints, ontoPlane, result);
  EXPECT_EQ(result.Collapsed, 0);
  EXPECT_EQ(result.Points, g.Points);
  EXPECT_EQ(result.Quads, g.Quads);
  // The dart again, one end of each diagonal held (a site, a curve point): the free end merges
  // into the held one, which stays where it was, with its constraint.
  g.Points = folded;
  g.Constraints[6].Kind = tqm::PointConstraint::Fixed; // (1, 1)
  g.Constraints[7].Kind = 0;                           // (2, 1), on curve 0
  tqm::collapseInvertedQuads(g.Points, g.Quads, g.Constraints, ontoPlane, result);
  expectCollapsedKeeping(g, result, { 6, 7 });
  EXPECT_NE(went(result, 11), went(result, 12)); // one free end merged
  // Held there, the merged point leaves two quads flat at it (smoothing would open them): no
  // better than the fold, so collapsing and smoothing keep nothing.
  EXPECT_EQ(tqm::invertedQuadCount(result.Points, result.Quads), 2);
  tqm::CollapsedQuadMesh kept;
  ASSERT_TRUE(tqm::collapseFoldsAndSmooth(
    g.Points,
    g.Quads,
    g.Constraints,
    ontoPlane,
    [](tqm::CollapsedQuadMesh&) { return tqm::Status(); },
    3,
    kept));
  EXPECT_EQ(kept.Collapsed, 0);
  EXPECT_TRUE(kept.Points.empty());
  // Both ends of each diagonal held: it stays.
  g.Constraints[12].Kind = tqm::PointConstraint::Fixed; // (2, 2), moved
  g.Constraints[11].Kind = 0;                           // (1, 2)
  tqm::collapseInvertedQuads(g.Points, g.Quads, g.Constraints, ontoPlane, result);
  EXPECT_EQ(result.Collapsed, 0);
  EXPECT_EQ(result.Quads, g.Quads);
  EXPECT_EQ(tqm::invertedQuadCount(result.Points, result.Quads), 1);
}

TEST(FoldedQuadCollapse, CollapsesAndSmoothsUntilNoFoldIsLeft)
{
  const DartGrid g = dartGrid();
  int smoothed = 0;
  const auto countSmoothing = [&](tqm::CollapsedQuadMesh& mesh)
  {
    ++smoothed;
    EXPECT_EQ(mesh.Points.size(), mesh.PointOrigin.size());
    EXPECT_EQ(mesh.Quads.size(), mesh.QuadOrigin.size());
    return tqm::Status();
  };
  tqm::CollapsedQuadMesh result;
  ASSERT_TRUE(tqm::collapseFoldsAndSmooth(
    g.Points, g.Quads, g.Constraints, ontoPlane, countSmoothing, 3, result));
  // One pass collapses the dart and smooths once; the next finds no fold and stops.
  EXPECT_EQ(result.Collapsed, 1);
  EXPECT_EQ(smoothed, 1);
  EXPECT_EQ(result.Quads.size(), g.Quads.size() - 1);
  EXPECT_EQ(tqm::invertedQuadCount(result.Points, result.Quads), 0);

  // A smoothing that fails is the loop's failure.
  const auto failing = [](tqm::CollapsedQuadMesh&) { return tqm::Status::Error("aborted"); };
  EXPECT_FALSE(
    tqm::collapseFoldsAndSmooth(g.Points, g.Quads, g.Constraints, ontoPlane, failing, 3, result));

  // No pass, or nothing collapsible (an end of each diagonal held): no mesh, no smoothing.
  smoothed = 0;
  ASSERT_TRUE(tqm::collapseFoldsAndSmooth(
    g.Points, g.Quads, g.Constraints, ontoPlane, countSmoothing, 0, result));
  EXPECT_EQ(result.Collapsed, 0);
  EXPECT_TRUE(result.Quads.empty());
  DartGrid held = g;
  held.Constraints[6].Kind = tqm::PointConstraint::Fixed;
  held.Constraints[12].Kind = tqm::PointConstraint::Fixed;
  held.Constraints[7].Kind = 0;
  held.Constraints[11].Kind = 0;
  ASSERT_TRUE(tqm::collapseFoldsAndSmooth(
    held.Points, held.Quads, held.Constraints, ontoPlane, countSmoothing, 3, result));
  EXPECT_EQ(result.Collapsed, 0);
  EXPECT_TRUE(result.Points.empty());
  EXPECT_EQ(smoothed, 0);
}

TEST(FoldedQuadCollapse, CountsFlatQuadsAsInverted)
{
  // Point (2, 1) pushed onto the diagonal from (1, 1) to (2, 2), a hair to its right: quad
  // (1, 1)-(2, 2) keeps a positive scaled Jacobian there (about 1e-9) but a corner of 180 degrees.
  DartGrid g = dartGrid();
  g.Points[12] = Eigen::Vector3d(2.0, 2.0, 0.0);
  EXPECT_EQ(tqm::invertedQuadCount(g.Points, g.Quads), 0);
  g.Points[7] = Eigen::Vector3d(1.5, 1.5 - 1e-9, 0.0);
  EXPECT_GT(tqm::ownWorstCorner(g.Points, g.Quads[g.Dart]), 0.0);
  EXPECT_EQ(tqm::invertedQuadCount(g.Points, g.Quads), 1);
  g.Points[7] = Eigen::Vector3d(1.5, 1.4, 0.0); // a corner of 169 degrees: a poor quad, not flat
  EXPECT_EQ(tqm::invertedQuadCount(g.Points, g.Quads), 0);
}

TEST(FoldedQuadCollapse, MergesIntoAHeldBoundaryPoint)
{
  // A dart against the boundary: point (1, 2) pushed to (0.3, 1.3), inside the triangle of (0, 1),
  // (1, 1) and (0, 2), so that quad (0, 1)-(1, 2) is reflex there. Each of its diagonals joins a
  // fixed boundary point and a free interior one: the free one merges into the boundary point,
  // which stays, and (0, 1)'s and (0, 2)'s neighbours along the boundary keep two edges or more.
  DartGrid g = dartGrid();
  g.Points[12] = Eigen::Vector3d(2.0, 2.0, 0.0);
  g.Points[11] = Eigen::Vector3d(0.3, 1.3, 0.0);
  const int dart = 4; // the quad of (0, 1), (1, 1), (1, 2) and (0, 2)
  ASSERT_EQ(g.Quads[dart], (std::array<int, 4>{ 5, 6, 11, 10 }));
  ASSERT_LE(tqm::ownWorstCorner(g.Points, g.Quads[dart]), 0.0);
  tqm::CollapsedQuadMesh result;
  tqm::collapseInvertedQuads(g.Points, g.Quads, g.Constraints, ontoPlane, result);
  expectCollapsedKeeping(g, result, { 5, 10 });
  EXPECT_NE(went(result, 6), went(result, 11)); // one free end merged
  EXPECT_EQ(std::count(result.QuadOrigin.begin(), result.QuadOrigin.end(), dart), 0);
}

namespace
{
/// A 6 x 4 grid, point (i, j) numbered i + 7 j, its boundary fixed and the inner points of row
/// j = 2 on curve 0; point (3, 3) pushed to (2.3, 2.3) (`mirrored`: to (3.7, 2.3)): quad
/// (2, 2)-(3, 3) (`mirrored`: (3, 2)-(4, 3)), in the row of quads along the curve, is the dart.
DartGrid curveRowGrid(bool mirrored)
{
  return mirrored ? unitGridWithDart(6, 4, 2, 3, 2, true) : unitGridWithDart(6, 4, 2, 2, 2);
}

/// Whether every side of the row j = 2 of curveRowGrid, (0, 2) to (6, 2), is a side of a quad.
bool curveKept(const tqm::CollapsedQuadMesh& mesh)
{
  for (int i = 0; i < 6; ++i)
  {
    const auto at = [&](int v)
    {
      return static_cast<int>(
        std::find(mesh.PointOrigin.begin(), mesh.PointOrigin.end(), v) - mesh.PointOrigin.begin());
    };
    const int a = at(14 + i), b = at(15 + i);
    const bool side = std::any_of(mesh.Quads.begin(),
      mesh.Quads.end(),
      [&](const std::array<int, 4>& quad)
      {
        for (int c = 0; c < 4; ++c)
        {
          if ((quad[c] == a && quad[(c + 1) % 4] == b) || (quad[c] == b && quad[(c + 1) % 4] == a))
          {
            return true;
          }
        }
        return false;
      });
    if (!side)
    {
      return false;
    }
  }
  return true;
}

/// The quads with a corner at a curve point between two sides along that curve.
int straightCurveCorners(const tqm::CollapsedQuadMesh& mesh)
{
  int count = 0;
  for (const auto& quad : mesh.Quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int kind = mesh.Constraints[quad[c]].Kind;
      count += kind >= 0 && mesh.Constraints[quad[(c + 1) % 4]].Kind == kind &&
        mesh.Constraints[quad[(c + 3) % 4]].Kind == kind;
    }
  }
  return count;
}

/// Plain averaging of the free points, in place, as a stand-in for stage 4's smoothing.
tqm::Status averageFreePoints(tqm::CollapsedQuadMesh& mesh)
{
  for (int sweep = 0; sweep < 50; ++sweep)
  {
    std::vector<Eigen::Vector3d> sum(mesh.Points.size(), Eigen::Vector3d::Zero());
    std::vector<int> count(mesh.Points.size(), 0);
    for (const auto& quad : mesh.Quads)
    {
      for (int c = 0; c < 4; ++c)
      {
        for (int side : { 1, 3 })
        {
          sum[quad[c]] += mesh.Points[quad[(c + side) % 4]];
          ++count[quad[c]];
        }
      }
    }
    for (size_t v = 0; v < mesh.Points.size(); ++v)
    {
      if (mesh.Constraints[v].Kind == tqm::PointConstraint::Free && count[v] > 0)
      {
        mesh.Points[v] = sum[v] / count[v];
      }
    }
  }
  return tqm::Status();
}
} // namespace

TEST(FoldedQuadCollapse, TurnsAnEdgeWhereACollapseBesideACurveLeavesAStraightCorner)
{
  // Either diagonal of the dart joins a curve point and a free one: the free one merges into the
  // curve point, and the other curve point of the dart keeps one quad above the curve, its corner
  // there straight (three points on the curve): flat whatever the free points do. The collapse
  // turns the edge between that quad and the one beyond its free corner that took over the merged
  // point's quads (the other way, its neighbour along the row, would leave the next curve point
  // with one quad), and the curve point has two quads again: plain averaging of the free points
  // then leaves nothing inverted or flat. The dart mirrored turns the other way.
  for (const bool mirrored : { false, true })
  {
    const DartGrid g = curveRowGrid(mirrored);
    ASSERT_EQ(tqm::invertedQuadCount(g.Points, g.Quads), 1) << mirrored;
    tqm::CollapsedQuadMesh result;
    tqm::collapseInvertedQuads(g.Points, g.Quads, g.Constraints, ontoPlane, result);
    EXPECT_EQ(result.Turned, 1) << mirrored;
    EXPECT_EQ(straightCurveCorners(result), 0) << mirrored;
    EXPECT_TRUE(curveKept(result)) << mirrored;
    expectCollapsedKeeping(g, result, { 15, 16, 17, 18, 19 });
    for (const auto& quad : result.Quads) // no point twice, no quad twice
    {
      EXPECT_EQ(std::set<int>(quad.begin(), quad.end()).size(), 4u);
      EXPECT_EQ(std::count(result.Quads.begin(), result.Quads.end(), quad), 1);
    }
    tqm::CollapsedQuadMesh smoothed;
    ASSERT_TRUE(tqm::collapseFoldsAndSmooth(
      g.Points, g.Quads, g.Constraints, ontoPlane, averageFreePoints, 3, smoothed));
    EXPECT_EQ(smoothed.Collapsed, 1) << mirrored;
    EXPECT_EQ(smoothed.Turned, 1) << mirrored;
    EXPECT_EQ(tqm::invertedQuadCount(smoothed.Points, smoothed.Quads), 0) << mirrored;
  }
}
