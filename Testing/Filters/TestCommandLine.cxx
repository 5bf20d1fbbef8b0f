// tqmesh end to end: success writes the mesh and the report; every bad input gives one line on
// stderr, exit code 1 and no output file.
#include "TestUtilities.h"

#include "LinearSubdivision.h"
#include "MeshIO.h"
#include "PolyDataAdapters.h"
#include "ProcessHeap.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <vtk_jsoncpp.h>
#include <vtk_zlib.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace tqm::test;

namespace
{
struct CommandResult
{
  int ExitCode = -1;
  std::string Out, Err;
};

std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool exists(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

CommandResult runTqmesh(const std::string& arguments)
{
  const std::string out = scratchFile("cli.stdout"), err = scratchFile("cli.stderr");
  const std::string command =
    std::string(TQMESH_EXECUTABLE) + " " + arguments + " > " + out + " 2> " + err;
  const int status = std::system(command.c_str());
  CommandResult run;
  run.ExitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.Out = slurp(out);
  run.Err = slurp(err);
  return run;
}

std::string writeFile(const std::string& name, const std::string& text)
{
  const std::string path = scratchFile(name);
  std::ofstream(path) << text;
  return path;
}

/// The bundled model's first curve, as vertex ids.
std::vector<int> hexnutCurve()
{
  std::ifstream in(dataFile("Models/hexnut-features.json"));
  Json::Value root;
  in >> root;
  std::vector<int> curve;
  for (const Json::Value& id : root["curves"][0])
  {
    curve.push_back(id.asInt());
  }
  return curve;
}

std::string list(const std::vector<int>& ids)
{
  std::string text = "[";
  for (size_t i = 0; i < ids.size(); ++i)
  {
    text += (i ? ", " : "") + std::to_string(ids[i]);
  }
  return text + "]";
}

/// quadCube() as OBJ text (split along one diagonal into triangles when `triangles`).
std::string cubeOBJ(int n, bool triangles, std::vector<int>& corners)
{
  const vtkSmartPointer<vtkPolyData> cube = quadCube(n, corners);
  std::ostringstream text;
  for (vtkIdType v = 0; v < cube->GetNumberOfPoints(); ++v)
  {
    const double* p = cube->GetPoint(v);
    text << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  auto quad = vtk::TakeSmartPointer(cube->GetPolys()->NewIterator());
  for (quad->GoToFirstCell(); !quad->IsDoneWithTraversal(); quad->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* q;
    quad->GetCurrentCell(size, q);
    if (triangles)
    {
      text << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << "\n";
      text << "f " << q[0] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
    }
    else
    {
      text << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
    }
  }
  return text.str();
}

/// Runs tqmesh on the bundled model with a feature file and expects a one-line error containing
/// `fragment`.
void expectFailure(const std::string& features,
  const std::string& fragment,
  const std::string& mesh = "")
{
  const std::string output = scratchFile("failed.vtp");
  std::remove(output.c_str());
  const std::string input = mesh.empty() ? dataFile("Models/hexnut.vtp") : mesh;
  const CommandResult run =
    runTqmesh(input + " -f " + writeFile("bad.json", features) + " -o " + output);
  EXPECT_EQ(run.ExitCode, 1) << run.Err;
  EXPECT_EQ(run.Err.rfind("tqmesh: error: ", 0), 0u) << run.Err;
  EXPECT_EQ(std::count(run.Err.begin(), run.Err.end(), '\n'), 1) << run.Err;
  EXPECT_NE(run.Err.find(fragment), std::string::npos) << run.Err;
  EXPECT_FALSE(exists(output));
}
} // namespace

TEST(tqmesh, WritesTheDecompositionAndTheReport)
{
  const std::string output = scratchFile("hexnut.vtp"), stats = scratchFile("hexnut-stats.json");
  std::remove(output.c_str());
  const CommandResult run =
    runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") +
      " -o " + output + " --stage harmonic --stats " + stats);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_TRUE(exists(output));
  EXPECT_NE(run.Out.find("dual is a triangulation"), std::string::npos) << run.Out;
  std::ifstream in(stats);
  Json::Value report;
  in >> report;
  EXPECT_EQ(report["input"]["vertices"].asInt(), 4350);
  EXPECT_EQ(report["input"]["eulerCharacteristic"].asInt(), 0);
  EXPECT_EQ(report["features"]["count"].asInt(), 27);
  EXPECT_TRUE(report["decomposition"]["closedBallProperty"].asBool());
  EXPECT_EQ(report["decomposition"]["cells"].size(), 27u);
  EXPECT_GT(report["seconds"]["harmonic"].asDouble(), 0.0);
}

TEST(tqmesh, RejectsEveryKindOfBadFeatureFile)
{
  const std::vector<int> c = hexnutCurve();
  const std::string three = "10, 800, 1600";
  expectFailure("{\"sites\": [" + three + ", 99999]}", "sites[3]: vertex id 99999 is out of range");
  expectFailure("{\"sites\": [" + three + ", [0, 0, 5]]}", "site 3: point (0, 0, 5) is");
  expectFailure(
    "{\"sites\": [" + three + "], \"curves\": [" + list(c) + ", " + list({ c[2], c[6] }) + "]}",
    "curve 0 and curve 1 both run along the edge from vertex");
  expectFailure("{\"sites\": [" + three + "], \"curves\": [" + list({ c[0], c[6], c[3] }) + "]}",
    "curve 0 intersects itself");
  expectFailure("{\"sites\": [10, 10, 800, 1600]}", "sites 0 and 1 are both at vertex 10");
  expectFailure("{\"sites\": [" + three + "]}", "only 3 features");
  expectFailure("{\"sites\": [1, 2, 3, 4], \"curve\": []}", "unknown key \"curve\"");
  expectFailure("{\"sites\": [1, 2", "not valid JSON");
}

TEST(tqmesh, RejectsNonManifoldMeshes)
{
  const std::string fin = writeFile(
    "fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  expectFailure(
    "{\"sites\": [0, 1, 2, 3]}", "non-manifold edge (0, 1) is shared by 3 triangles", fin);
  // Two tetrahedra touching at vertex 0: every edge has two triangles, but vertex 0 has two fans
  // (before this was checked, stage 2 ran its 40 rounds and failed on a fan of T).
  const std::string bowTie = writeFile("bowtie.off",
    "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0.3 0.3 1\n-1 0 0\n0 -1 0\n-0.3 -0.3 -1\n"
    "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n3 0 5 4\n3 0 4 6\n3 4 5 6\n3 5 0 6\n");
  expectFailure("{\"sites\": [1, 2, 3, 4, 5, 6]}",
    "vertex 0 is not manifold: its 6 triangles form more than one fan",
    bowTie);
}

TEST(tqmesh, RejectsTheKnownBadSharedMeshes)
{
  // MANIFEST.md's known-bad meshes fail at once, naming what is wrong with them.
  if (sharedFile("meshes/MANIFEST.md").empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  const std::string sites = "{\"sites\": [0, 1000, 2000]}";
  expectFailure(sites, "non-manifold edge", sharedFile("meshes/crank.off"));
  expectFailure(sites, "are at the same position", sharedFile("meshes/elephant-with-holes.off"));
}

TEST(tqmesh, ChecksItsOutputsBeforeTheWork)
{
  // A bad output name fails at once, before the input is read (no stage's line on stdout), with
  // the reason, and leaves nothing behind: no output, no probe.
  const std::string run =
    dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") + " -o ";
  const std::string good = scratchFile("checked.vtp");
  const std::string missing = scratchFile("no-such-folder") + "/q.vtp";
  const std::vector<std::pair<std::string, std::string>> cases = {
    { missing, "cannot write " + missing + " (No such file or directory)" },
    { scratchFile("q.xyz"),
      "unknown output format '.xyz' (use .vtp, .vtk, .obj, .ply, .stl or .off)" },
    { good + " --patches " + scratchFile("p.txt"), "p.txt: unknown output format '.txt'" },
    { good + " --stats " + missing, "cannot write " + missing },
    { scratchFile("folder.vtp"),
      "cannot write " + scratchFile("folder.vtp") + " (it is a folder)" },
    { scratchFile("q"), "no extension to choose the output format by (use .vtp," },
  };
  std::filesystem::create_directories(scratchFile("folder.vtp"));
  for (const auto& [arguments, fragment] : cases)
  {
    std::remove(good.c_str());
    const CommandResult result = runTqmesh(run + arguments);
    EXPECT_EQ(result.ExitCode, 1) << arguments;
    EXPECT_NE(result.Err.find(fragment), std::string::npos) << result.Err;
    EXPECT_EQ(result.Out.find("features:"), std::string::npos) << result.Out;
    EXPECT_FALSE(exists(good));
  }
  for (const auto& entry : std::filesystem::directory_iterator(scratchFile("")))
  {
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos)
      << entry.path();
  }
}

TEST(tqmesh, NamesNoFileTwice)
{
  // Two outputs of one name would share a temporary file; an output over the input would replace
  // what the run read. Both are command-line errors (exit code 2), found before any work.
  const std::string input = scratchFile("named-twice.vtp");
  std::filesystem::copy_file(
    dataFile("Models/hexnut.vtp"), input, std::filesystem::copy_options::overwrite_existing);
  const std::string before = slurp(input);
  const std::string run = input + " -f " + dataFile("Models/hexnut-features.json");
  const std::string out = scratchFile("twice.vtp");
  const std::string relative = std::filesystem::relative(out).string(); // to the tests' folder
  const std::vector<std::pair<std::string, std::string>> cases = {
    { " -o " + out + " --patches " + scratchFile(".") + "/twice.vtp",
      "named by both -o and --patches" },
    { " -o " + relative + " --patches ./" + relative, "named by both -o and --patches" },
    { " -o " + input, "named by both the input and -o" },
    { " -o " + out + " --stats " + dataFile("Models/hexnut-features.json"),
      "named by both -f and --stats" },
  };
  for (const auto& [arguments, fragment] : cases)
  {
    std::remove(out.c_str());
    const CommandResult result = runTqmesh(run + arguments);
    EXPECT_EQ(result.ExitCode, 2) << arguments;
    EXPECT_NE(result.Err.find(fragment), std::string::npos) << result.Err;
    EXPECT_FALSE(exists(out));
  }
  EXPECT_EQ(slurp(input), before);
}

TEST(MeshIO, StagedOutputsReplaceAllOrNone)
{
  // A rename that fails half-way (here: the second staged file went missing) puts back the files
  // the first ones replaced and leaves neither new file.
  const std::string first = scratchFile("staged-first.json"),
                    second = scratchFile("staged-second.json");
  std::string error;
  ASSERT_TRUE(tqmesh::writeText("old first", first, error)) << error;
  std::remove(second.c_str());
  {
    tqmesh::StagedOutputs outputs;
    ASSERT_TRUE(tqmesh::writeText("new first", outputs.stage(first), error)) << error;
    const std::string lost = outputs.stage(second);
    ASSERT_TRUE(tqmesh::writeText("new second", lost, error)) << error;
    std::remove(lost.c_str());
    EXPECT_FALSE(outputs.commit(error));
    EXPECT_NE(error.find("cannot write " + second), std::string::npos) << error;
  }
  EXPECT_EQ(slurp(first), "old first");
  EXPECT_FALSE(exists(second));
  {
    tqmesh::StagedOutputs outputs;
    ASSERT_TRUE(tqmesh::writeText("new first", outputs.stage(first), error)) << error;
    ASSERT_TRUE(tqmesh::writeText("new second", outputs.stage(second), error)) << error;
    EXPECT_TRUE(outputs.commit(error)) << error;
  }
  EXPECT_EQ(slurp(first), "new first");
  EXPECT_EQ(slurp(second), "new second");
  for (const auto& entry : std::filesystem::directory_iterator(scratchFile("")))
  {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".previous-"), std::string::npos) << name;
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;
  }
}

TEST(tqmesh, RejectsCoincidentVertices)
{
  // Two triangles sharing a corner position but not the vertex: a tear.
  const std::string torn = writeFile(
    "torn.off", "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n2 0 0\n1 1 0\n3 0 1 2\n3 3 4 5\n");
  expectFailure("{\"sites\": [0, 4]}", "vertices 1 and 3 are at the same position (1, 0, 0)", torn);
}

TEST(tqmesh, LeavesOutPolygonsWithoutArea)
{
  // A triangle written with a corner twice in a row, (a, b, b, c), is the triangle (a, b, c); one
  // using a point twice, (a, a, b), has no area (what welding a sliver's points leaves) and is left
  // out, with a line saying so: the same surface as without them.
  constexpr int n = 4;
  std::vector<int> corners;
  std::string text = cubeOBJ(n, true, corners);
  const size_t first = text.find("\nf ") + 1, end = text.find('\n', first);
  std::istringstream face(text.substr(first + 2, end - first - 2));
  std::string a, b, c;
  face >> a >> b >> c;
  text.replace(first, end - first, "f " + a + " " + b + " " + b + " " + c);
  text += "f " + a + " " + a + " " + b + "\n";
  const std::string mesh = writeFile("cube-repeats.obj", text);
  const std::string stats = scratchFile("cube.json");
  const CommandResult run =
    runTqmesh(mesh + " -f " + writeFile("cube-corners.json", "{\"sites\": " + list(corners) + "}") +
      " -o " + scratchFile("cube.vtp") + " --stage harmonic --stats " + stats);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Err.find("split 1 polygons"), std::string::npos) << run.Err;
  EXPECT_NE(run.Err.find("left out 1 polygons of the input with fewer than three distinct corners"),
    std::string::npos)
    << run.Err;
  std::ifstream in(stats);
  Json::Value report;
  in >> report;
  EXPECT_EQ(report["input"]["triangles"].asInt(), 2 * 6 * n * n);
  EXPECT_EQ(report["input"]["eulerCharacteristic"].asInt(), 2);
}

TEST(tqmesh, SplitsPolygonsIntoTriangles)
{
  // A mesh of quads (as many OBJ files are) is split into triangles, its points kept, so the
  // features' vertex ids still hold; the run says so in one line, and gives a closed quad mesh as
  // the same surface split beforehand does (which gets no such line).
  constexpr int n = 8;
  std::vector<int> corners;
  const std::string quads = writeFile("cube-quads.obj", cubeOBJ(n, false, corners));
  const std::string triangles = writeFile("cube-triangles.obj", cubeOBJ(n, true, corners));
  const std::string features = writeFile("cube-corners.json", "{\"sites\": " + list(corners) + "}");
  for (const bool split : { true, false })
  {
    const std::string output = scratchFile(split ? "cube-q.vtp" : "cube-t.vtp");
    const std::string stats = scratchFile("cube.json");
    const CommandResult run = runTqmesh((split ? quads : triangles) + " -f " + features + " -o " +
      output + " --stats " + stats + " --threads 1");
    ASSERT_EQ(run.ExitCode, 0) << run.Err;
    const std::string note = "split " + std::to_string(6 * n * n) + " polygons";
    EXPECT_EQ(run.Err.find(note) != std::string::npos, split) << run.Err;
    std::ifstream in(stats);
    Json::Value report;
    in >> report;
    EXPECT_EQ(report["input"]["triangles"].asInt(), 2 * 6 * n * n);
    EXPECT_EQ(report["input"]["eulerCharacteristic"].asInt(), 2);
    EXPECT_EQ(report["quality"]["scaledJacobianBelow0"].asInt(), 0);
    EXPECT_EQ(report["quality"]["relativeFeatureAlignmentError"].asDouble(), 0.0);
    std::string error;
    const vtkSmartPointer<vtkPolyData> mesh = tqmesh::readMesh(output, error);
    ASSERT_TRUE(mesh) << error;
    const Json::Value& q = report["quads"];
    EXPECT_EQ(mesh->GetNumberOfPolys(), q["quads"].asInt());
    EXPECT_EQ(mesh->GetPolys()->GetMaxCellSize(), 4);
    EXPECT_EQ(mesh->GetNumberOfPoints(), q["quads"].asInt() + 2); // closed, genus 0: V - F = 2
  }
}

TEST(tqmesh, GivesTheSameLargeMeshOnAnyNumberOfThreads)
{
  // Above 50K unknowns stage 1 factors with supernodal CHOLMOD (on BLAS), and from a resolution of
  // 24 stage 4 splits coarse to fine: the bunny split twice into four (53K vertices; its sites'
  // ids stay) goes both ways, and one thread or two must write the same file.
  const std::string bunny = sharedFile("meshes/bunny.obj");
  const std::string features = sharedFile("features/bunny-sites16.json");
  if (bunny.empty() || features.empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  std::string error;
  const vtkSmartPointer<vtkPolyData> input = tqmesh::readMesh(bunny, error);
  ASSERT_TRUE(input) << error;
  tqm::SurfaceMesh mesh, once, twice;
  ASSERT_TRUE(tqm::surfaceMeshFromPolyData(input, mesh).ok());
  ASSERT_TRUE(tqm::linearSubdivision(mesh, once).ok());
  ASSERT_TRUE(tqm::linearSubdivision(once, twice).ok());
  ASSERT_GT(twice.vertexCount(), 50000);
  vtkNew<vtkPolyData> split;
  split->SetPoints(tqm::pointsOf(twice.vertexPositions()));
  vtkNew<vtkCellArray> triangles;
  for (int f = 0; f < twice.faceCount(); ++f)
  {
    const vtkIdType corner[3] = { twice.faces()(f, 0), twice.faces()(f, 1), twice.faces()(f, 2) };
    triangles->InsertNextCell(3, corner);
  }
  split->SetPolys(triangles);
  const std::string off = scratchFile("bunny-split-twice.off");
  ASSERT_TRUE(tqmesh::writeMesh(split, off, error)) << error;
  const std::string arguments = off + " -f " + features + " --stats ";
  const CommandResult one = runTqmesh(
    arguments + scratchFile("large-1.json") + " -o " + scratchFile("large-1.vtp") + " --threads 1");
  ASSERT_EQ(one.ExitCode, 0) << one.Err;
  const CommandResult two = runTqmesh(
    arguments + scratchFile("large-2.json") + " -o " + scratchFile("large-2.vtp") + " --threads 2");
  ASSERT_EQ(two.ExitCode, 0) << two.Err;
  std::ifstream in(scratchFile("large-1.json"));
  Json::Value report;
  in >> report;
  EXPECT_GT(report["quads"]["coarseToFineSplit"].asInt(), 1) << "split coarse to fine";
  const std::string serial = slurp(scratchFile("large-1.vtp"));
  EXPECT_GT(serial.size(), 100000u);
  EXPECT_TRUE(serial == slurp(scratchFile("large-2.vtp")));
}

TEST(tqmesh, ReportsUsageAndIOErrors)
{
  CommandResult run = runTqmesh("--help");
  EXPECT_EQ(run.ExitCode, 0);
  EXPECT_NE(run.Out.find("usage: tqmesh"), std::string::npos);
  run = runTqmesh(dataFile("Models/hexnut.vtp"));
  EXPECT_EQ(run.ExitCode, 2);
  run = runTqmesh("missing.off -f x.json -o y.vtp");
  EXPECT_EQ(run.ExitCode, 1);
  EXPECT_NE(run.Err.find("cannot open missing.off"), std::string::npos) << run.Err;
  run = runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") +
    " -o /nonexistent-folder/out.vtp");
  EXPECT_EQ(run.ExitCode, 1);
  EXPECT_NE(run.Err.find("cannot write /nonexistent-folder/out.vtp"), std::string::npos) << run.Err;
  const std::string output = scratchFile("kept-out.vtp");
  run = runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") +
    " -o " + output + " --stats /nonexistent-folder/s.json");
  EXPECT_EQ(run.ExitCode, 1);
  EXPECT_NE(run.Err.find("cannot write /nonexistent-folder/s.json"), std::string::npos) << run.Err;
  EXPECT_FALSE(exists(output)) << "a failed run must leave no output at all";
  run = runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") +
    " -o out.vtp --stage optimal");
  EXPECT_EQ(run.ExitCode, 2);
  EXPECT_NE(run.Err.find("unknown stage 'optimal'"), std::string::npos) << run.Err;
}

TEST(MeshIO, WritesEveryFormatAndReadsItBack)
{
  auto mesh = readHexnut();
  for (const char* ext : { "vtp", "vtk", "obj", "ply", "stl", "off" })
  {
    const std::string path = scratchFile(std::string("hexnut.") + ext);
    std::string error;
    ASSERT_TRUE(tqmesh::writeMesh(mesh, path, error)) << ext << ": " << error;
    auto back = tqmesh::readMesh(path, error);
    ASSERT_TRUE(back) << ext << ": " << error;
    EXPECT_EQ(back->GetNumberOfPolys(), mesh->GetNumberOfPolys()) << ext;
    if (std::string(ext) !=
      "stl") // STL stores triangles only, and vtkSTLReader merges their corners
    {
      EXPECT_EQ(back->GetNumberOfPoints(), mesh->GetNumberOfPoints()) << ext;
    }
  }
}

TEST(tqmesh, AcceptsFeaturesAsVTP)
{
  // The bundled features as a .vtp with positions only (no MeshVertexId): they must snap back.
  auto mesh = readHexnut();
  vtkSmartPointer<vtkPolyData> features = readHexnutFeatures(mesh);
  vtkNew<vtkPolyData> positions;
  positions->ShallowCopy(features);
  positions->GetPointData()->RemoveArray("MeshVertexId");
  const std::string path = scratchFile("hexnut-features.vtp"), output = scratchFile("out.vtp");
  std::string error;
  ASSERT_TRUE(tqmesh::writeMesh(positions, path, error)) << error;
  const CommandResult run =
    runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + path + " -o " + output);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find("features: 27;"), std::string::npos) << run.Out;
}

TEST(tqmesh, WritesTheBaseTriangulation)
{
  const std::string output = scratchFile("T.obj"), stats = scratchFile("T.json");
  const std::string patches = scratchFile("patches.vtp");
  const CommandResult run =
    runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") +
      " --stage base -o " + output + " --stats " + stats + " --patches " + patches);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  std::ifstream in(stats);
  Json::Value report;
  in >> report;
  const Json::Value& base = report["base"];
  EXPECT_EQ(base["eulerCharacteristic"].asInt(), 0);
  EXPECT_GT(base["insertedSites"].asInt(), 0);
  EXPECT_EQ(base["vertices"].asInt() - base["edges"].asInt() + base["triangles"].asInt(), 0);
  EXPECT_EQ(
    3 * base["triangles"].asInt(), 2 * base["edges"].asInt()); // closed: two triangles an edge
  EXPECT_EQ(base["invertedPatchTriangles"].asInt(), 0);
  // The patch layout: one patch per triangle of T, every cell in one.
  std::string patchError;
  auto layout = tqmesh::readMesh(patches, patchError);
  ASSERT_TRUE(layout) << patchError;
  EXPECT_EQ(layout->GetNumberOfPolys(), base["patchTriangles"].asInt());
  vtkDataArray* patch = layout->GetCellData()->GetArray("BaseTriangle");
  ASSERT_NE(patch, nullptr);
  EXPECT_EQ(patch->GetRange()[0], 0);
  EXPECT_EQ(patch->GetRange()[1], base["triangles"].asInt() - 1);
  ASSERT_NE(layout->GetPointData()->GetArray("BaseCoordinates"), nullptr);
  ASSERT_NE(layout->GetPointData()->GetArray("OriginalPointId"), nullptr);
  // The OBJ holds T's triangles, closed and consistently oriented.
  std::string error;
  auto T = tqmesh::readMesh(output, error);
  ASSERT_TRUE(T) << error;
  EXPECT_EQ(T->GetNumberOfPolys(), base["triangles"].asInt());
  EXPECT_EQ(T->GetNumberOfLines(), 0);
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < T->GetNumberOfCells(); ++c)
  {
    T->GetCellPoints(c, npts, pts);
    ASSERT_EQ(npts, 3);
    for (int k = 0; k < 3; ++k)
    {
      ++directed[{ pts[k], pts[(k + 1) % 3] }];
    }
  }
  for (const auto& [edge, count] : directed)
  {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({ edge.second, edge.first }), 1u);
  }
}

TEST(tqmesh, WritesTheQuadMesh)
{
  const std::string output = scratchFile("Q.obj"), stats = scratchFile("Q.json");
  const CommandResult run =
    runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") +
      " --stage quads --resolution 6 --matching weight -o " + output + " --stats " + stats);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  std::ifstream in(stats);
  Json::Value report;
  in >> report;
  const Json::Value& q = report["quads"];
  EXPECT_GT(q["matchedPairs"].asInt(), 0);
  // Regular templates have 36 quads at resolution 6, singular ones 27.
  EXPECT_EQ(
    q["quads"].asInt(), 36 * q["matchedPairs"].asInt() + 27 * q["unmatchedTriangles"].asInt());
  EXPECT_TRUE(report["seconds"].isMember("quads"));
  std::string error;
  auto mesh = tqmesh::readMesh(output, error);
  ASSERT_TRUE(mesh) << error;
  EXPECT_EQ(mesh->GetNumberOfPolys(), q["quads"].asInt());
  EXPECT_EQ(mesh->GetNumberOfPoints(), q["vertices"].asInt());
  for (const char* bad : { "--resolution 0",
         "--resolution 2.5",
         "--matching best",
         "--mu 2",
         "--rectangle-weight 1.5",
         "--min-edge-ratio 1",
         "--short-edges 1.5",
         "--convergence 2",
         "--flip-angle 45",
         "--coarse-to-fine 1.5",
         "--split-iterations -1",
         "--split-corner-sweeps 2.5",
         "--harmonic-fields" })
  {
    const CommandResult wrong =
      runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") +
        " --stage quads -o " + scratchFile("never.obj") + " " + bad);
    EXPECT_EQ(wrong.ExitCode, 2) << bad;
    EXPECT_EQ(std::count(wrong.Err.begin(), wrong.Err.end(), '\n'), 1) << wrong.Err;
  }
}

TEST(tqmesh, ShortEdgesReachStageThree)
{
  // The hex nut's T has no edge below 0.15 of the mean: the default gives the uniform templates'
  // count (36 quads a pair, 27 an unpaired triangle at resolution 6); with 1 every edge shorter
  // than the mean gets fewer.
  const auto quads = [](const std::string& ratio)
  {
    const std::string stats = scratchFile("short.json");
    const CommandResult run =
      runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") +
        " --stage quads --resolution 6 -o " + scratchFile("short.vtp") + " --stats " + stats +
        (ratio.empty() ? "" : " --short-edges " + ratio));
    EXPECT_EQ(run.ExitCode, 0) << run.Err;
    std::ifstream in(stats);
    Json::Value report;
    in >> report;
    const Json::Value& q = report["quads"];
    return std::make_pair(
      q["quads"].asInt(), 36 * q["matchedPairs"].asInt() + 27 * q["unmatchedTriangles"].asInt());
  };
  const auto [byDefault, uniform] = quads("");
  EXPECT_EQ(byDefault, uniform);
  EXPECT_EQ(quads("0"), std::make_pair(uniform, uniform));
  const auto [fewer, asUniform] = quads("1");
  EXPECT_EQ(asUniform, uniform);
  EXPECT_LT(fewer, uniform);
}

TEST(tqmesh, StopsSmoothingOnceConverged)
{
  // --convergence reaches stage 4: with 0 every sweep runs, with a whole edge the first cycle (a
  // solved sweep and a local one) is enough.
  const auto sweeps = [](const std::string& convergence)
  {
    const std::string output = scratchFile("converged.vtp");
    const CommandResult run =
      runTqmesh(dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json") +
        " -o " + output + " --iterations 8 --convergence " + convergence);
    EXPECT_EQ(run.ExitCode, 0) << run.Err;
    std::string error;
    auto mesh = tqmesh::readMesh(output, error);
    EXPECT_TRUE(mesh) << error;
    return mesh ? mesh->GetFieldData()->GetArray("SmoothingIterations")->GetComponent(0, 0) : -1.0;
  };
  EXPECT_EQ(sweeps("0"), 8);
  EXPECT_EQ(sweeps("1"), 2);
}

TEST(tqmesh, SmoothsCoarseToFine)
{
  // --coarse-to-fine 2 at resolution 4: stage 3 at 2, its quads split into 2 x 2 by stage 4 (the
  // counts of resolution 4: 64 per pair, 48 per unpaired triangle); a split that does not divide
  // the resolution is refused, and no file is left.
  const std::string output = scratchFile("split.vtp"), stats = scratchFile("split.json");
  const std::string inputs =
    dataFile("Models/hexnut.vtp") + " -f " + dataFile("Models/hexnut-features.json");
  const CommandResult run = runTqmesh(inputs + " --resolution 4 --coarse-to-fine 2 -o " + output +
    " --stats " + stats + " --split-iterations 4 --split-corner-sweeps 3");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  std::ifstream in(stats);
  Json::Value report;
  in >> report;
  const Json::Value& q = report["quads"];
  EXPECT_EQ(
    q["quads"].asInt(), 16 * q["matchedPairs"].asInt() + 12 * q["unmatchedTriangles"].asInt());
  EXPECT_EQ(report["quality"]["scaledJacobianBelow0"].asInt(), 0);
  std::string error;
  auto mesh = tqmesh::readMesh(output, error);
  ASSERT_TRUE(mesh) << error;
  vtkFieldData* fd = mesh->GetFieldData();
  EXPECT_LE(fd->GetArray("SmoothingIterations")->GetComponent(0, 0), 4);
  EXPECT_LE(fd->GetArray("CornerSweeps")->GetComponent(0, 0), 3);
  EXPECT_GT(fd->GetArray("CoarseCornerSweeps")->GetComponent(0, 0), 3) << "--corner-sweeps (20)";
  const CommandResult fractional = runTqmesh(inputs + " --resolution 4 --coarse-to-fine 2 -o " +
    scratchFile("never-fractional.vtp") + " --split-corner-sweeps 2.5");
  EXPECT_EQ(fractional.ExitCode, 2);
  EXPECT_NE(fractional.Err.find("--split-corner-sweeps needs a whole number"), std::string::npos)
    << fractional.Err;
  const std::string never = scratchFile("never-split.vtp");
  const CommandResult wrong = runTqmesh(inputs + " --resolution 4 --coarse-to-fine 3 -o " + never);
  EXPECT_NE(wrong.ExitCode, 0);
  EXPECT_EQ(std::count(wrong.Err.begin(), wrong.Err.end(), '\n'), 1) << wrong.Err;
  EXPECT_NE(wrong.Err.find("not a multiple of the coarse-to-fine split 3"), std::string::npos)
    << wrong.Err;
  EXPECT_FALSE(std::ifstream(never).good());
}

TEST(tqmesh, CutsCurvesWhereTheyCross)
{
  // The hex nut's features and two curves crossing on its top face: both are cut where they
  // cross, and the quad mesh follows all four pieces, meeting at the crossing.
  std::ifstream in(dataFile("Models/hexnut-features.json"));
  Json::Value features;
  in >> features;
  const auto point = [](double x, double y)
  {
    Json::Value p(Json::arrayValue);
    for (double c : { x, y, 0.3 })
    {
      p.append(c);
    }
    return p;
  };
  for (const auto& [from, to] : { std::pair{ point(0.55, -0.2), point(0.55, 0.2) },
         std::pair{ point(0.5, 0.0), point(0.75, 0.0) } })
  {
    Json::Value curve(Json::arrayValue);
    curve.append(from);
    curve.append(to);
    features["curves"].append(curve);
  }
  const std::string output = scratchFile("crossing.vtp"), stats = scratchFile("crossing.json");
  const CommandResult run = runTqmesh(dataFile("Models/hexnut.vtp") + " -f " +
    writeFile("crossing-features.json", Json::writeString(Json::StreamWriterBuilder(), features)) +
    " -o " + output + " --stats " + stats);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  std::ifstream statsIn(stats);
  Json::Value report;
  statsIn >> report;
  const std::string notes = Json::writeString(Json::StreamWriterBuilder(), report["features"]);
  for (const char* curve : { "curve 20", "curve 21" })
  {
    EXPECT_NE(
      notes.find(std::string(curve) +
        " crosses or touches other curves or sites away from its ends: cut there, at 1 vertex"),
      std::string::npos)
      << notes;
  }
  EXPECT_EQ(report["features"]["count"].asInt(), 31); // 27, and the two curves as four segments
  EXPECT_EQ(report["quality"]["scaledJacobianBelow0"].asInt(), 0);
  EXPECT_LT(report["quality"]["relativeFeatureAlignmentError"].asDouble(), 1e-6);
  EXPECT_LT(report["quality"]["relativeHausdorffDistance"].asDouble(), 0.01);
}

TEST(tqmesh, RunsTheWholePipelineByDefault)
{
  const std::string output = scratchFile("final.vtp"), stats = scratchFile("final.json");
  const CommandResult run = runTqmesh(dataFile("Models/hexnut.vtp") + " -f " +
    dataFile("Models/hexnut-features.json") + " -o " + output + " --stats " + stats);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  std::ifstream in(stats);
  Json::Value report;
  in >> report;
  const Json::Value& q = report["quality"];
  for (const char* key : { "meanCornerDeviation",
         "p95CornerDeviation",
         "minScaledJacobian",
         "relativeHausdorffDistance",
         "relativeFeatureAlignmentError",
         "valenceHistogram",
         "extraordinaryVertexCount",
         "maxEdgeRatio",
         "edgeRatioAbove10",
         "maxBend",
         "foldedOverQuads" })
  {
    EXPECT_TRUE(q.isMember(key)) << key;
  }
  // The hex nut's quads are held to 1:10 (MinEdgeRatio), and stage 3 makes none thinner.
  EXPECT_EQ(q["edgeRatioAbove10"].asInt(), 0);
  EXPECT_LE(q["maxEdgeRatio"].asDouble(), 10.0);
  EXPECT_EQ(q["foldedOverQuads"].asInt(), 0); // its creases are all curves
  EXPECT_LT(q["maxBend"].asDouble(), 20.0);
  EXPECT_NE(run.Out.find("0 quads longer than 10 times their width, 0 folded over a ridge"),
    std::string::npos)
    << run.Out;
  EXPECT_LT(q["relativeHausdorffDistance"].asDouble(), 0.01);
  EXPECT_LT(q["relativeFeatureAlignmentError"].asDouble(), 1e-6);
  EXPECT_TRUE(report["seconds"].isMember("smooth"));
  // Nothing to collapse on the hex nut, and so no edge turned beside a curve.
  for (const char* key : { "collapsedFolds", "turnedEdges" })
  {
    ASSERT_TRUE(report["quads"].isMember(key)) << key;
    EXPECT_EQ(report["quads"][key].asInt(), 0) << key;
  }
  // The user's decomposition is reported as with --stage harmonic, from stage 2's first round
  // (stage 1 does not run on its own).
  EXPECT_EQ(report["features"]["count"].asInt(), 27);
  EXPECT_TRUE(report["decomposition"]["closedBallProperty"].asBool());
  EXPECT_EQ(report["decomposition"]["cells"].size(), 27u);
  EXPECT_GT(report["harmonicSeconds"]["solves"].asDouble(), 0.0);
  EXPECT_FALSE(report["seconds"].isMember("harmonic"));
  // Stage 2's phases add up to no more than the stage (each is timed inside it).
  double phases = 0.0;
  for (const char* phase : { "harmonic", "triangulation", "insertion", "layout" })
  {
    ASSERT_TRUE(report["baseSeconds"].isMember(phase)) << phase;
    EXPECT_GE(report["baseSeconds"][phase].asDouble(), 0.0) << phase;
    phases += report["baseSeconds"][phase].asDouble();
  }
  EXPECT_GT(report["baseSeconds"]["harmonic"].asDouble(), 0.0);
  EXPECT_GT(report["baseSeconds"]["layout"].asDouble(), 0.0);
  EXPECT_LE(phases, report["seconds"]["base"].asDouble());
  EXPECT_NE(run.Out.find("dual is a triangulation"), std::string::npos) << run.Out;
  std::string error;
  auto mesh = tqmesh::readMesh(output, error);
  ASSERT_TRUE(mesh) << error;
  for (const char* name : { "ScaledJacobian", "MinAngle", "MaxAngle", "TemplatePatch" })
  {
    EXPECT_NE(mesh->GetCellData()->GetArray(name), nullptr) << name;
  }
  EXPECT_NE(mesh->GetPointData()->GetArray("Valence"), nullptr);
}

TEST(tqmesh, PatchesNeedTheBaseStage)
{
  const CommandResult run = runTqmesh(dataFile("Models/hexnut.vtp") + " -f " +
    dataFile("Models/hexnut-features.json") + " --stage harmonic -o " + scratchFile("cells.vtp") +
    " --patches " + scratchFile("never.vtp"));
  EXPECT_EQ(run.ExitCode, 2);
  EXPECT_NE(run.Err.find("--patches needs a stage after harmonic"), std::string::npos) << run.Err;
}

TEST(MeshIO, ReadsGzipCompressedMeshes)
{
  auto mesh = readHexnut();
  const std::string plain = scratchFile("hexnut.off"), packed = scratchFile("hexnut.off.gz");
  std::string error;
  ASSERT_TRUE(tqmesh::writeMesh(mesh, plain, error)) << error;
  std::ifstream in(plain, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  gzFile out = gzopen(packed.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(gzwrite(out, bytes.data(), static_cast<unsigned>(bytes.size())),
    static_cast<int>(bytes.size()));
  gzclose(out);
  auto back = tqmesh::readMesh(packed, error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  EXPECT_EQ(back->GetNumberOfPolys(), mesh->GetNumberOfPolys());
}

TEST(MeshIO, RejectsBinarySTLThatPromisesMoreThanItHolds)
{
  // 80-byte header, then a count of 10^9 triangles, then almost nothing.
  std::string bytes(80, ' ');
  const unsigned count = 1000000000u;
  for (int k = 0; k < 4; ++k)
  {
    bytes.push_back(static_cast<char>((count >> (8 * k)) & 0xff));
  }
  bytes += std::string(100, '\0');
  const std::string path = writeFile("huge.stl", bytes);
  std::string error;
  EXPECT_FALSE(tqmesh::readMesh(path, error));
  EXPECT_NE(error.find("not a valid STL file"), std::string::npos) << error;
}

TEST(MeshIO, RejectsHeadersDeclaringMoreThanTheFileHolds)
{
  const std::string ply = writeFile("huge.ply",
    "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\n"
    "property float z\nend_header\n0 0 0\n");
  const std::string vtk = writeFile("huge.vtk",
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 1000000000000 float\n0 0 0\n");
  std::string error;
  EXPECT_FALSE(tqmesh::readMesh(ply, error));
  EXPECT_NE(error.find("element 'vertex' has a bad count"), std::string::npos) << error;
  EXPECT_FALSE(tqmesh::readMesh(vtk, error));
  EXPECT_NE(error.find("more than the file can hold"), std::string::npos) << error;
}

TEST(tqmesh, GivesTheSameMeshWithTheCLibrarysHeap)
{
  // The heap policy changes where blocks live, never a value: TQMESH_SYSTEM_HEAP=1 (glibc's
  // defaults) must give the same file.
  const std::string arguments = dataFile("Models/hexnut.vtp") + " -f " +
    dataFile("Models/hexnut-features.json") + " --resolution 4 -o ";
  const CommandResult tuned = runTqmesh(arguments + scratchFile("heap-tuned.vtp"));
  ASSERT_EQ(tuned.ExitCode, 0) << tuned.Err;
  setenv("TQMESH_SYSTEM_HEAP", "1", 1);
  const CommandResult plain = runTqmesh(arguments + scratchFile("heap-system.vtp"));
  unsetenv("TQMESH_SYSTEM_HEAP");
  ASSERT_EQ(plain.ExitCode, 0) << plain.Err;
  const std::string mesh = slurp(scratchFile("heap-tuned.vtp"));
  EXPECT_GT(mesh.size(), 10000u);
  EXPECT_TRUE(mesh == slurp(scratchFile("heap-system.vtp")));
}

TEST(tqmesh, GivesTheSameMeshOnAnyNumberOfThreads)
{
  // Stage 4's sweeps and stage 2's patch maps run on vtkSMPTools' threads: one thread or three must
  // write the same file. Armadillo (16K quads) is large enough for the sweeps to go parallel.
  const std::string mesh = sharedFile("meshes/armadillo.off");
  const std::string features = sharedFile("features/armadillo-sites48.json");
  if (mesh.empty() || features.empty())
  {
    GTEST_SKIP() << "../shared/data is not here";
  }
  const std::string arguments = mesh + " -f " + features + " -o ";
  const CommandResult one = runTqmesh(arguments + scratchFile("threads-1.vtp") + " --threads 1");
  ASSERT_EQ(one.ExitCode, 0) << one.Err;
  const CommandResult three = runTqmesh(arguments + scratchFile("threads-3.vtp") + " --threads 3");
  ASSERT_EQ(three.ExitCode, 0) << three.Err;
  const std::string serial = slurp(scratchFile("threads-1.vtp"));
  EXPECT_GT(serial.size(), 100000u);
  EXPECT_TRUE(serial == slurp(scratchFile("threads-3.vtp")));
  const CommandResult none = runTqmesh(arguments + scratchFile("threads-0.vtp") + " --threads 0");
  EXPECT_EQ(none.ExitCode, 2);
  EXPECT_NE(none.Err.find("--threads needs a number from 1 to 1024"), std::string::npos)
    << none.Err;
}

#if defined(__GLIBC__)
#include <malloc.h>

TEST(ProcessHeap, ServesLargeBlocksFromTheHeapAndReusesThem)
{
  // ctest runs every test in a process of its own: the policy stays in this one. (Under valgrind,
  // whose malloc ignores mallopt, this fails: the policy is off there.)
  // By default half the machine's memory, from 1 GiB to the largest top pad malloc takes.
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
  const std::uint64_t half = static_cast<std::uint64_t>(pages) * pageSize / 2;
  EXPECT_EQ(
    tqmesh::defaultHeapReserve(), std::clamp<std::uint64_t>(half, std::uint64_t(1) << 30, INT_MAX));
  if (!std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"))
  {
    GTEST_SKIP() << "no transparent huge pages on this kernel";
  }
  auto* const before = static_cast<char*>(sbrk(0));
  constexpr std::size_t reserve = std::size_t(256) << 20;
  ASSERT_TRUE(tqmesh::configureProcessHeap(reserve));
  EXPECT_GE(static_cast<char*>(sbrk(0)) - before, static_cast<std::ptrdiff_t>(reserve));
  // By default glibc maps a block this large on its own (hblkhd counts such blocks) and unmaps it
  // at free.
  constexpr std::size_t large = std::size_t(100) << 20;
  const std::size_t mappedBefore = mallinfo2().hblkhd;
  char* volatile block = static_cast<char*>(std::malloc(large));
  ASSERT_NE(block, nullptr);
  block[large - 1] = 1;
  EXPECT_EQ(mallinfo2().hblkhd, mappedBefore);
  EXPECT_LE(block + large, static_cast<char*>(sbrk(0)));
  char* const first = block;
  std::free(block);
  block = static_cast<char*>(std::malloc(large));
  EXPECT_EQ(block, first); // reused, not given back and mapped again
  std::free(block);
}
#endif
