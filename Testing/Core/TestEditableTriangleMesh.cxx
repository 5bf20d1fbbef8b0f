// Cutting face sets out of an EditableTriangleMesh as disks: the local vertices (one per fan of
// joined corners, so a cut vertex is repeated), the boundary loop, and the shapes that are not
// disks, each with its own message.
#include "EditableTriangleMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace
{
using tqm::EditableTriangleMesh;
using tqm::LocalDisk;

const auto joined = [](int, int) { return false; };

/// A fan of `n` triangles around vertex 0 in the plane (vertices 1..n on a circle; closed, so
/// vertex 0 is inside, when `closed`).
EditableTriangleMesh fan(int n, bool closed)
{
  EditableTriangleMesh mesh;
  mesh.addVertex(Eigen::Vector3d::Zero());
  const int rim = closed ? n : n + 1;
  for (int k = 0; k < rim; ++k)
  {
    const double a = 2.0 * M_PI * k / n * (closed ? 1.0 : 0.5);
    mesh.addVertex(Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
  }
  for (int k = 0; k < n; ++k)
  {
    mesh.addFace({ 0, 1 + k, 1 + (k + 1) % rim }, 0, k);
  }
  return mesh;
}

std::vector<int> allFaces(const EditableTriangleMesh& mesh)
{
  std::vector<int> faces(mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    faces[f] = f;
  }
  return faces;
}

TEST(EditableTriangleMesh, CutsAClosedFanOutAsADisk)
{
  const EditableTriangleMesh mesh = fan(6, true);
  LocalDisk disk;
  ASSERT_TRUE(mesh.localDisk(allFaces(mesh), joined, disk).ok());
  EXPECT_EQ(disk.VertexOrigin.size(), 7u);
  // The rim in the faces' direction, from the smallest local vertex on it.
  ASSERT_EQ(disk.Boundary.size(), 6u);
  for (size_t k = 0; k < disk.Boundary.size(); ++k)
  {
    EXPECT_EQ(disk.VertexOrigin[disk.Boundary[k]], 1 + static_cast<int>(k));
  }
}

TEST(EditableTriangleMesh, RepeatsAVertexOnACut)
{
  // Cut along the spoke 0-1: the rim vertex 1 has a corner on either side of the cut, so it is two
  // local vertices; the centre's corners stay joined around the other spokes, one vertex. The
  // boundary runs 0 -> 1 -> 2 ... 6 -> 1' -> back to 0.
  const EditableTriangleMesh mesh = fan(6, true);
  const auto cut = [](int a, int b) { return std::min(a, b) == 0 && std::max(a, b) == 1; };
  LocalDisk disk;
  ASSERT_TRUE(mesh.localDisk(allFaces(mesh), cut, disk).ok());
  EXPECT_EQ(disk.VertexOrigin.size(), 8u);
  ASSERT_EQ(disk.Boundary.size(), 8u);
  EXPECT_EQ(std::count(disk.VertexOrigin.begin(), disk.VertexOrigin.end(), 0), 1);
  EXPECT_EQ(std::count(disk.VertexOrigin.begin(), disk.VertexOrigin.end(), 1), 2);
  std::vector<int> loop;
  for (int l : disk.Boundary)
  {
    loop.push_back(disk.VertexOrigin[l]);
  }
  std::rotate(loop.begin(), std::find(loop.begin(), loop.end(), 0), loop.end());
  EXPECT_EQ(loop, (std::vector<int>{ 0, 1, 2, 3, 4, 5, 6, 1 }));
}

TEST(EditableTriangleMesh, NamesWhatIsNotADisk)
{
  LocalDisk disk;
  // Two triangles sharing only vertex 0: two disks, Euler characteristic 2 together.
  {
    EditableTriangleMesh mesh;
    for (const Eigen::Vector3d& p : { Eigen::Vector3d(0, 0, 0),
           Eigen::Vector3d(1, 0, 0),
           Eigen::Vector3d(1, 1, 0),
           Eigen::Vector3d(-1, 0, 0),
           Eigen::Vector3d(-1, -1, 0) })
    {
      mesh.addVertex(p);
    }
    mesh.addFace({ 0, 1, 2 }, 0, 0);
    mesh.addFace({ 0, 3, 4 }, 0, 1);
    const tqm::Status st = mesh.localDisk(allFaces(mesh), joined, disk);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("Euler characteristic 2"), std::string::npos) << st.message();
  }
  // A closed fan cut along two spokes falls apart: two boundary loops.
  {
    const EditableTriangleMesh mesh = fan(6, true);
    const auto cut = [](int a, int b)
    { return std::min(a, b) == 0 && (std::max(a, b) == 1 || std::max(a, b) == 4); };
    const tqm::Status st = mesh.localDisk(allFaces(mesh), cut, disk);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("not a disk"), std::string::npos) << st.message();
    EXPECT_EQ(mesh.components(allFaces(mesh), cut).size(), 2u);
  }
  // An octahedron: closed, no boundary at all.
  {
    EditableTriangleMesh mesh;
    for (const Eigen::Vector3d& p : { Eigen::Vector3d(1, 0, 0),
           Eigen::Vector3d(-1, 0, 0),
           Eigen::Vector3d(0, 1, 0),
           Eigen::Vector3d(0, -1, 0),
           Eigen::Vector3d(0, 0, 1),
           Eigen::Vector3d(0, 0, -1) })
    {
      mesh.addVertex(p);
    }
    for (const std::array<int, 3>& f : { std::array<int, 3>{ 0, 2, 4 },
           { 2, 1, 4 },
           { 1, 3, 4 },
           { 3, 0, 4 },
           { 2, 0, 5 },
           { 1, 2, 5 },
           { 3, 1, 5 },
           { 0, 3, 5 } })
    {
      mesh.addFace(f, 0, 0);
    }
    const tqm::Status st = mesh.localDisk(allFaces(mesh), joined, disk);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("0 boundary edges"), std::string::npos) << st.message();
  }
  // A band: a ring of 8 triangles between two squares, Euler characteristic 0.
  {
    EditableTriangleMesh mesh;
    for (int k = 0; k < 4; ++k)
    {
      const double a = M_PI / 2 * k;
      mesh.addVertex(Eigen::Vector3d(std::cos(a), std::sin(a), 0));
      mesh.addVertex(Eigen::Vector3d(2 * std::cos(a), 2 * std::sin(a), 0));
    }
    for (int k = 0; k < 4; ++k)
    {
      const int i = 2 * k, o = 2 * k + 1, i2 = (2 * k + 2) % 8, o2 = (2 * k + 3) % 8;
      mesh.addFace({ i, o, o2 }, 0, 0);
      mesh.addFace({ i, o2, i2 }, 0, 0);
    }
    tqm::Status st = mesh.localDisk(allFaces(mesh), joined, disk);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("Euler characteristic 0"), std::string::npos) << st.message();
    // With a triangle apart the Euler characteristic is 1, but there are three boundary loops.
    const int a = mesh.addVertex(Eigen::Vector3d(5, 0, 0));
    const int b = mesh.addVertex(Eigen::Vector3d(6, 0, 0));
    const int c = mesh.addVertex(Eigen::Vector3d(5, 1, 0));
    mesh.addFace({ a, b, c }, 0, 0);
    st = mesh.localDisk(allFaces(mesh), joined, disk);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("more than one boundary loop"), std::string::npos) << st.message();
  }
}

TEST(EditableTriangleMesh, KnowsTheFaceAcrossEveryEdgeAfterSplits)
{
  // across() answers from neighbours kept up to date by addFace and splitEdge; compare it with a
  // search of all faces after splits of inner, rim and freshly made edges.
  EditableTriangleMesh mesh = fan(6, true);
  mesh.splitEdge(0, 1, 0.5);  // a spoke (two faces): vertex 7
  mesh.splitEdge(2, 3, 0.25); // the rim (one face): 8
  mesh.splitEdge(7, 2, 0.5);  // an edge the first split made: 9
  mesh.splitEdge(0, 7, 0.5);  // half of the first spoke: 10
  mesh.splitEdge(10, 9, 0.5); // an edge of two faces that two splits made: 11
  ASSERT_EQ(mesh.vertexCount(), 12);
  ASSERT_EQ(mesh.faceCount(), 6 + 2 + 1 + 2 + 2 + 2);
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = mesh.Faces[f][c], b = mesh.Faces[f][(c + 1) % 3];
      int expected = -1, found = 0;
      for (int g = 0; g < mesh.faceCount(); ++g)
      {
        const auto& h = mesh.Faces[g];
        const bool hasA = std::find(h.begin(), h.end(), a) != h.end();
        const bool hasB = std::find(h.begin(), h.end(), b) != h.end();
        if (g != f && hasA && hasB)
        {
          expected = g;
          ++found;
        }
      }
      ASSERT_LE(found, 1) << "edge " << a << "-" << b << " is not manifold";
      EXPECT_EQ(mesh.across(f, a, b), expected) << "face " << f << ", edge " << a << "-" << b;
      EXPECT_EQ(mesh.across(f, b, a), expected) << "face " << f << ", edge " << b << "-" << a;
    }
  }
}

TEST(EdgeSet, ContainsExactlyTheInsertedEdges)
{
  tqm::EdgeSet set;
  set.insert(3, 1);
  set.insert(1, 7);
  EXPECT_TRUE(set.contains(1, 3));
  EXPECT_TRUE(set.contains(3, 1));
  EXPECT_TRUE(set.contains(7, 1));
  // Both ends in the set, the edge not; an end beyond every inserted vertex; an end never seen.
  EXPECT_FALSE(set.contains(3, 7));
  EXPECT_FALSE(set.contains(1, 100));
  EXPECT_FALSE(set.contains(0, 1));
  EXPECT_FALSE(tqm::EdgeSet().contains(0, 1));
}

} // namespace
