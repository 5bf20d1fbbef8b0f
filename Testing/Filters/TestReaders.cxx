#include "TestUtilities.h"

#include "vtkFeatureJSONReader.h"
#include "vtkIndexedOBJReader.h"
#include "vtkOFFReader.h"
#include "vtkPLYMeshReader.h"

#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

using namespace tqm::test;

namespace
{
std::string writeFile(const std::string& name, const std::string& text)
{
  const std::string path = scratchFile(name);
  std::ofstream(path) << text;
  return path;
}

/// Appends a value's bytes in the given byte order (the tests run on little-endian machines).
template<typename T>
void appendBytes(std::string& out, T value, bool bigEndian)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (bigEndian)
  {
    std::reverse(bytes, bytes + sizeof(T));
  }
  out.append(bytes, sizeof(T));
}

/// Reads a feature file against the bundled model; returns the error text ("" on success).
std::string featureError(const std::string& json, vtkSmartPointer<vtkPolyData>* output = nullptr)
{
  static auto mesh = readHexnut();
  vtkNew<vtkFeatureJSONReader> reader;
  reader->SetFileName(writeFile("features.json", json).c_str());
  reader->SetMeshData(mesh);
  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  const int status = reader->GetExecutive()->Update();
  if (output)
  {
    *output = reader->GetOutput();
  }
  EXPECT_EQ(status == 1, errors->Messages.empty());
  return errors->Messages;
}
} // namespace

TEST(vtkFeatureJSONReader, ReadsIdsAndPositions)
{
  vtkSmartPointer<vtkPolyData> features;
  ASSERT_EQ(
    featureError(
      R"({"sites": [5, [0.5, 0.25, 0.3]], "curves": [[1, 2, 3], [[0, 0, 0], 7]]})", &features),
    "");
  EXPECT_EQ(features->GetNumberOfPoints(), 7);
  EXPECT_EQ(features->GetNumberOfVerts(), 2);
  EXPECT_EQ(features->GetNumberOfLines(), 2);
  vtkDataArray* ids = features->GetPointData()->GetArray("MeshVertexId");
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->GetComponent(0, 0), 5);
  EXPECT_EQ(ids->GetComponent(1, 0), -1);
  double p[3];
  features->GetPoint(1, p);
  EXPECT_EQ(p[1], 0.25);
  double q[3];
  readHexnut()->GetPoint(5, q);
  features->GetPoint(0, p);
  EXPECT_EQ(p[0], q[0]);
}

TEST(vtkFeatureJSONReader, NamesTheOffendingEntry)
{
  // Where and why, as jsoncpp says it.
  EXPECT_NE(
    featureError("{\"sites\": [1, 2,}").find("not valid JSON: Line 1, Column 17: Syntax error"),
    std::string::npos);
  EXPECT_NE(featureError("{\"sites\": [1, 2").find("not valid JSON"), std::string::npos);
  EXPECT_NE(featureError(R"({"site": [1]})").find("unknown key \"site\""), std::string::npos);
  EXPECT_NE(featureError(R"({"sites": 3})").find("must be arrays"), std::string::npos);
  EXPECT_NE(featureError(R"({"curves": [[1, 2], [3, "x"]]})")
              .find("curves[1][1]: expected a vertex id or [x, y, z]"),
    std::string::npos);
  EXPECT_NE(
    featureError(R"({"curves": [[1]]})").find("curves[0]: expected an array of at least 2 points"),
    std::string::npos);
  EXPECT_NE(featureError(R"({"sites": [1, 99999]})")
              .find("sites[1]: vertex id 99999 is out of range (the mesh has 4350 vertices)"),
    std::string::npos);
}

TEST(vtkFeatureJSONReader, NeedsTheMeshForVertexIds)
{
  vtkNew<vtkFeatureJSONReader> reader;
  reader->SetFileName(writeFile("ids.json", R"({"sites": [1]})").c_str());
  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("a vertex id needs the mesh"), std::string::npos)
    << errors->Messages;
}

TEST(vtkOFFReader, ReadsPolygonsAndSkipsCommentsAndColours)
{
  // Colours of 4 values (RGBA) and of 3 (RGB, whose values must not be taken for the next
  // vertex's coordinates), per vertex and per face.
  const std::string rgba =
    "COFF # coloured\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n1 1 0 0 0 0 255\n0 1 0 0 0 0 "
    "255\n3 0 1 2\n# a comment line\n3 0 2 3 200 200 200\n";
  const std::string rgb =
    "COFF\n4 2 0\n0 0 0 1 0 0\n1 0 0 1 0 0\n1 1 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n3 0 2 3\n";
  for (const auto& [name, text] : { std::pair{ "rgba.off", rgba }, std::pair{ "rgb.off", rgb } })
  {
    vtkNew<vtkOFFReader> reader;
    reader->SetFileName(writeFile(name, text).c_str());
    reader->Update();
    vtkPolyData* out = reader->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), 4) << name;
    ASSERT_EQ(out->GetNumberOfPolys(), 2) << name;
    for (vtkIdType i = 0; i < 4; ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      EXPECT_EQ(p[0], i == 1 || i == 2 ? 1.0 : 0.0) << name << " " << i;
      EXPECT_EQ(p[1], i >= 2 ? 1.0 : 0.0) << name << " " << i;
      EXPECT_EQ(p[2], 0.0) << name << " " << i;
    }
  }
}

TEST(vtkOFFReader, ReportsMalformedFiles)
{
  vtkNew<vtkOFFReader> reader;
  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  reader->SetFileName(writeFile("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("line 6: face 0 has a bad vertex index"), std::string::npos)
    << errors->Messages;
  // A corner count beyond the vertex count is refused before anything is allocated for it.
  reader->SetFileName(
    writeFile("corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000000 0 1 2\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("line 6: bad corner count of face 0"), std::string::npos)
    << errors->Messages;
  reader->SetFileName(writeFile("notoff.off", "PLY\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("not an OFF file"), std::string::npos);
}

namespace
{
/// Both text readers' number test writes its first point as "+0.5 -2e-3 1E2": read exactly.
void expectFirstPointIsTheSignedExponents(vtkPolyData* mesh)
{
  double p[3];
  mesh->GetPoint(0, p);
  EXPECT_EQ(p[0], 0.5);
  EXPECT_EQ(p[1], -2e-3);
  EXPECT_EQ(p[2], 100.0);
}
} // namespace

TEST(vtkOFFReader, ParsesNumbersWholeAndFinite)
{
  // Tabs, CRLF line ends, a leading '+', exponents: read exactly.
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(
    writeFile("numbers.off", "OFF\r\n3\t1 0\r\n+0.5 -2e-3 1E2\r\n1 0 0\n0 1 0\n3 0 +1 2\r\n")
      .c_str());
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  expectFirstPointIsTheSignedExponents(reader->GetOutput());
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 1);
  // A token that is only partly a number, a non-finite coordinate, an overflow: rejected.
  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  int file = 0; // a new name each time: the same name would not read again
  for (const char* coordinate : { "1.0x", "nan", "inf", "1e999", "+-1" })
  {
    errors->Messages.clear();
    reader->SetFileName(writeFile("badnumber" + std::to_string(file++) + ".off",
      std::string("OFF\n3 1 0\n0 0 ") + coordinate + "\n1 0 0\n0 1 0\n3 0 1 2\n")
                          .c_str());
    EXPECT_EQ(reader->GetExecutive()->Update(), 0) << coordinate;
    EXPECT_NE(errors->Messages.find("line 3: bad coordinates of vertex 0"), std::string::npos)
      << coordinate << ": " << errors->Messages;
  }
}

TEST(vtkIndexedOBJReader, KeepsTheFileVertexNumbering)
{
  // Per-face normals: vtkOBJReader would split every vertex; this reader must keep 4 points.
  const std::string path = writeFile("square.obj",
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 -1\nf 1//1 2//1 3//1\nf 1/5/2 3/6/2 "
    "-1/7/2\n");
  vtkNew<vtkIndexedOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 4);
  ASSERT_EQ(out->GetNumberOfPolys(), 2);
  vtkIdType npts;
  const vtkIdType* pts;
  out->GetCellPoints(1, npts, pts);
  ASSERT_EQ(npts, 3);
  EXPECT_EQ(pts[2], 3); // -1 is the last vertex
}

TEST(vtkIndexedOBJReader, ReportsBadFaces)
{
  vtkNew<vtkIndexedOBJReader> reader;
  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  reader->SetFileName(writeFile("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("face 0 refers to vertex 4, but the file has 3 vertices"),
    std::string::npos)
    << errors->Messages;
}

TEST(vtkIndexedOBJReader, ParsesLinesTokenByToken)
{
  // Tabs, CRLF, a '+', exponents, a colour after the coordinates; faces of 3 and 4 corners.
  vtkNew<vtkIndexedOBJReader> reader;
  reader->SetFileName(writeFile("tokens.obj",
    "# square\r\nv\t+0.5 -2e-3 1E2 1 0 0\r\nv 1 0 0\nv 1 1 0\nv 0 1 0\n\nf 1 2 3 4\r\nf 1/1 3/3 "
    "4/4\n")
                        .c_str());
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  expectFirstPointIsTheSignedExponents(reader->GetOutput());
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 2);
  vtkIdType npts;
  const vtkIdType* pts;
  reader->GetOutput()->GetCellPoints(0, npts, pts);
  EXPECT_EQ(npts, 4);
  // Each malformed line is named.
  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  int file = 0; // a new name each time: the same name would not read again
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
         { "v 0 0\n", "line 1: bad vertex coordinates" },
         { "v 0 0 nan\n", "line 1: bad vertex coordinates" },
         { "v 0 0 1.0x\n", "line 1: bad vertex coordinates" },
         { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "line 4: a face needs at least 3 corners" },
         { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "line 4: bad face corner 'x'" },
         { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 0 2\n", "line 4: bad face corner '0'" } })
  {
    errors->Messages.clear();
    reader->SetFileName(writeFile("badline" + std::to_string(file++) + ".obj", text).c_str());
    EXPECT_EQ(reader->GetExecutive()->Update(), 0) << text;
    EXPECT_NE(errors->Messages.find(message), std::string::npos)
      << text << ": " << errors->Messages;
  }
}

TEST(vtkFeatureJSONReader, SurvivesPathologicalNumbersAndNesting)
{
  EXPECT_NE(featureError(R"({"sites": [1e19]})").find("sites[0]: the vertex id is too large"),
    std::string::npos);
  const std::string deep = "{\"sites\": " + std::string(5000, '[') + std::string(5000, ']') + "}";
  EXPECT_NE(featureError(deep).find("not valid JSON"), std::string::npos);
}

TEST(vtkIndexedOBJReader, ResolvesNegativeIndicesAgainstTheVerticesReadSoFar)
{
  const std::string path = writeFile("relative.obj",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf -3 -2 -1\n");
  vtkNew<vtkIndexedOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkIdType npts;
  const vtkIdType* pts;
  reader->GetOutput()->GetCellPoints(1, npts, pts);
  ASSERT_EQ(npts, 3);
  EXPECT_EQ(pts[0], 3);
  EXPECT_EQ(pts[2], 5);
}

TEST(vtkOFFReader, DoesNotTrustHeaderCounts)
{
  vtkNew<vtkOFFReader> reader;
  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  reader->SetFileName(writeFile("huge.off", "OFF\n1000000000000 1 0\n0 0 0\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("bad coordinates of vertex 1"), std::string::npos)
    << errors->Messages;
}

TEST(vtkPLYMeshReader, ReadsAsciiAndSkipsOtherProperties)
{
  const std::string path = writeFile("square.ply",
    "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\nproperty float x\nproperty "
    "float y\n"
    "property float z\nproperty uchar red\nelement face 2\nproperty list uchar int vertex_indices\n"
    "property int flags\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
    "0 0 0 255\n1 0 0 255\n1 1 0 0\n0 1 0 0\n3 0 1 2 7\n3 0 2 3 7\n0 1\n");
  vtkNew<vtkPLYMeshReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetOutput()->GetNumberOfPoints(), 4);
  ASSERT_EQ(reader->GetOutput()->GetNumberOfPolys(), 2);
  double p[3];
  reader->GetOutput()->GetPoint(2, p);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[1], 1.0);
}

TEST(vtkPLYMeshReader, ReportsBadIndicesAndShortBodies)
{
  vtkNew<vtkPLYMeshReader> reader;
  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  const std::string header =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
    "y\nproperty float z\nelement face 1\nproperty list uchar int "
    "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  reader->SetFileName(writeFile("badindex.ply", header + "3 0 1 7\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("face 0 refers to vertex 7, but the file has 3 vertices"),
    std::string::npos)
    << errors->Messages;
  reader->SetFileName(writeFile("short.ply", header + "3 0 1\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("face 0 ends early"), std::string::npos) << errors->Messages;
  // No face of fewer than three corners is passed over in silence, nor a property of no element.
  reader->SetFileName(writeFile("edge.ply", header + "2 0 1\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(
    errors->Messages.find("face 0 has 2 corners (a face needs three or more)"), std::string::npos)
    << errors->Messages;
  reader->SetFileName(
    writeFile("orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("property line before any element: 'property float x'"),
    std::string::npos)
    << errors->Messages;
}

TEST(vtkPLYMeshReader, ReadsBinaryOfEitherByteOrder)
{
  // Mixed value types, a skipped scalar and a skipped list, and a face of four corners.
  const double x[4] = { 0.5, 1.5, 1.5, 0.5 };
  const float y[4] = { -1.25f, -1.25f, 2.0f, 2.0f };
  const std::int16_t z[4] = { -3, -3, 300, -32768 };
  for (const bool big : { false, true })
  {
    std::string ply = std::string("ply\nformat ") +
      (big ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nelement vertex 4\nproperty double x\nproperty uchar flag\nproperty float y\n"
      "property int16 z\nelement face 2\nproperty list uchar float uv\nproperty list uint8 "
      "uint32 vertex_indices\nend_header\n";
    for (int v = 0; v < 4; ++v)
    {
      appendBytes(ply, x[v], big);
      appendBytes(ply, std::uint8_t(200), big);
      appendBytes(ply, y[v], big);
      appendBytes(ply, z[v], big);
    }
    for (const std::vector<std::uint32_t>& face :
      { std::vector<std::uint32_t>{ 0, 1, 2, 3 }, std::vector<std::uint32_t>{ 2, 1, 0 } })
    {
      appendBytes(ply, std::uint8_t(2), big);
      appendBytes(ply, std::numeric_limits<float>::quiet_NaN(), big); // skipped: not checked
      appendBytes(ply, 0.75f, big);
      appendBytes(ply, static_cast<std::uint8_t>(face.size()), big);
      for (std::uint32_t c : face)
      {
        appendBytes(ply, c, big);
      }
    }
    const std::string name = big ? "big.ply" : "little.ply";
    vtkNew<vtkPLYMeshReader> reader;
    reader->SetFileName(writeFile(name, ply).c_str());
    reader->Update();
    vtkPolyData* mesh = reader->GetOutput();
    ASSERT_EQ(mesh->GetNumberOfPoints(), 4) << name;
    for (int v = 0; v < 4; ++v)
    {
      double p[3];
      mesh->GetPoint(v, p);
      EXPECT_EQ(p[0], x[v]) << name;
      EXPECT_EQ(p[1], y[v]) << name;
      EXPECT_EQ(p[2], z[v]) << name;
    }
    ASSERT_EQ(mesh->GetNumberOfPolys(), 2) << name;
    vtkIdType n;
    const vtkIdType* corners;
    mesh->GetPolys()->GetCellAtId(0, n, corners);
    ASSERT_EQ(n, 4) << name;
    EXPECT_EQ(corners[3], 3) << name;
    mesh->GetPolys()->GetCellAtId(1, n, corners);
    ASSERT_EQ(n, 3) << name;
    EXPECT_EQ(corners[0], 2) << name;

    // Cut inside the last face's indices.
    vtkNew<ErrorCatcher> errors;
    errors->watch(reader);
    reader->SetFileName(writeFile("cut-" + name, ply.substr(0, ply.size() - 2)).c_str());
    EXPECT_EQ(reader->GetExecutive()->Update(), 0) << name;
    EXPECT_NE(errors->Messages.find("face 1 ends early"), std::string::npos) << errors->Messages;
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0) << name;

    // A coordinate that is not a number: the first vertex's x (the first value of the body).
    std::string nan = ply;
    std::string bytes;
    appendBytes(bytes, std::numeric_limits<double>::quiet_NaN(), big);
    nan.replace(nan.find("end_header\n") + 11, 8, bytes);
    errors->Messages.clear();
    reader->SetFileName(writeFile("nan-" + name, nan).c_str());
    EXPECT_EQ(reader->GetExecutive()->Update(), 0) << name;
    EXPECT_NE(errors->Messages.find("vertex 0 has a coordinate that is not a finite number"),
      std::string::npos)
      << errors->Messages;
  }
}

TEST(vtkPLYMeshReader, ReadsAsciiValuesAcrossLinesAndRejectsNonNumbers)
{
  const std::string header = "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float "
                             "x\r\nproperty float y\r\nproperty float z\r\nelement face "
                             "1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n";
  vtkNew<vtkPLYMeshReader> reader;
  // PLY's ASCII body is a stream of values: line breaks and tabs are only spaces.
  reader->SetFileName(
    writeFile("wrapped.ply", header + "0 0\r\n0 +1e0\t0 0\n0 1 0 3\n0 1\n2").c_str());
  reader->Update();
  ASSERT_EQ(reader->GetOutput()->GetNumberOfPolys(), 1);
  double p[3];
  reader->GetOutput()->GetPoint(1, p);
  EXPECT_EQ(p[0], 1.0);

  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  const std::pair<std::string, std::string> bad[] = {
    { "0 0 0 nan 0 0 0 1 0 3 0 1 2", "vertex 1 has a value that is not a finite number" },
    { "0 0 0 1 0 0 0 1 0 3 0 1 2x", "face 0 has a value that is not a finite number" },
    { "0 0 0 1 0 0 0 1 0 3.5 0 1 2", "face 0 has a bad list size" },
    { "0 0 0 1 0 0 0 1 0 3 0 1.5 2", "face 0 has a bad vertex index" },
  };
  int file = 0;
  for (const auto& [body, message] : bad)
  {
    errors->Messages.clear();
    const std::string name = "bad" + std::to_string(file++) + ".ply";
    reader->SetFileName(writeFile(name, header + body + "\n").c_str());
    EXPECT_EQ(reader->GetExecutive()->Update(), 0) << body;
    EXPECT_NE(errors->Messages.find(message), std::string::npos)
      << body << ": " << errors->Messages;
  }
  errors->Messages.clear();
  reader->SetFileName(
    writeFile("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n").c_str());
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_NE(errors->Messages.find("no end_header"), std::string::npos) << errors->Messages;
}
