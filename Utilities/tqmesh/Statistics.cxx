#include "Statistics.h"

#include "EdgeKey.h"

#include <cctype>

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <vector>

namespace tqmesh
{

namespace
{
int intValue(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? static_cast<int>(a->GetComponent(0, 0)) : 0;
}

/// Indices i where the field-data array `name` has a value other than `expected`.
Json::Value indicesNotEqual(vtkFieldData* fd, const char* name, int expected)
{
  Json::Value list(Json::arrayValue);
  if (vtkDataArray* a = fd->GetArray(name))
  {
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      if (static_cast<int>(a->GetComponent(i, 0)) != expected)
      {
        list.append(static_cast<Json::Int64>(i));
      }
    }
  }
  return list;
}

/// V - E + F of the polygons of a mesh, edges counted once.
long long eulerCharacteristic(vtkPolyData* mesh)
{
  // A sorted list of keys, not a std::set: a tree node per edge was 2 % of tqmesh's time.
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * static_cast<size_t>(mesh->GetNumberOfCells()));
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, npts, pts);
    for (vtkIdType k = 0; k < npts && npts > 2; ++k)
    {
      edges.push_back(
        tqm::edgeKey(static_cast<int>(pts[k]), static_cast<int>(pts[(k + 1) % npts])));
    }
  }
  std::sort(edges.begin(), edges.end());
  const auto distinct = std::unique(edges.begin(), edges.end()) - edges.begin();
  return static_cast<long long>(mesh->GetNumberOfPoints()) - static_cast<long long>(distinct) +
    mesh->GetNumberOfPolys();
}
} // namespace

void Statistics::setInput(vtkPolyData* mesh, vtkPolyData* features)
{
  Json::Value& input = this->Root["input"];
  input["vertices"] = static_cast<Json::Int64>(mesh->GetNumberOfPoints());
  input["triangles"] = static_cast<Json::Int64>(mesh->GetNumberOfPolys());
  input["eulerCharacteristic"] = static_cast<Json::Int64>(eulerCharacteristic(mesh));
  Json::Value& given = this->Root["features"];
  given["sites"] = static_cast<Json::Int64>(features->GetNumberOfVerts());
  given["curves"] = static_cast<Json::Int64>(features->GetNumberOfLines());
}

void Statistics::setDecomposition(vtkPolyData* decomposition, const std::string& prefix)
{
  vtkFieldData* fd = decomposition->GetFieldData();
  const auto named = [&prefix](const char* name) { return prefix + name; };
  this->Root["features"]["count"] = intValue(fd, named("FeatureCount").c_str());
  if (auto* names =
        vtkStringArray::SafeDownCast(fd->GetAbstractArray(named("FeatureNames").c_str())))
  {
    Json::Value& list = this->Root["features"]["names"];
    for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
    {
      list.append(names->GetValue(i));
    }
  }
  if (auto* notes =
        vtkStringArray::SafeDownCast(fd->GetAbstractArray(named("FeatureNotes").c_str())))
  {
    Json::Value& list = this->Root["features"]["notes"] = Json::Value(Json::arrayValue);
    for (vtkIdType i = 0; i < notes->GetNumberOfValues(); ++i)
    {
      list.append(notes->GetValue(i));
    }
  }

  Json::Value& topology = this->Root["decomposition"];
  topology["closedBallProperty"] = intValue(fd, named("ClosedBallProperty").c_str()) == 1;
  vtkDataArray* junctions = fd->GetArray(named("JunctionCellCount").c_str());
  topology["junctions"] = static_cast<Json::Int64>(junctions ? junctions->GetNumberOfTuples() : 0);
  topology["nonDiskCells"] = indicesNotEqual(fd, named("CellIsDisk").c_str(), 1);
  topology["nonTriangularJunctions"] = indicesNotEqual(fd, named("JunctionCellCount").c_str(), 3);
  Json::Value& repeated = topology["repeatedInterfaces"] = Json::Value(Json::arrayValue);
  if (vtkDataArray* pairs = fd->GetArray(named("RepeatedInterfaces").c_str()))
  {
    for (vtkIdType i = 0; i < pairs->GetNumberOfTuples(); ++i)
    {
      Json::Value pair(Json::arrayValue);
      pair.append(static_cast<int>(pairs->GetComponent(i, 0)));
      pair.append(static_cast<int>(pairs->GetComponent(i, 1)));
      repeated.append(pair);
    }
  }
  Json::Value& cells = topology["cells"] = Json::Value(Json::arrayValue);
  vtkDataArray* vertices = fd->GetArray(named("CellVertexCount").c_str());
  vtkDataArray* components = fd->GetArray(named("CellComponentCount").c_str());
  vtkDataArray* euler = fd->GetArray(named("CellEulerCharacteristic").c_str());
  for (vtkIdType c = 0; vertices && components && euler && c < vertices->GetNumberOfTuples(); ++c)
  {
    Json::Value cell;
    cell["vertices"] = static_cast<int>(vertices->GetComponent(c, 0));
    cell["components"] = static_cast<int>(components->GetComponent(c, 0));
    cell["eulerCharacteristic"] = static_cast<int>(euler->GetComponent(c, 0));
    cells.append(cell);
  }
  Json::Value& problems = topology["problems"] = Json::Value(Json::arrayValue);
  if (auto* text =
        vtkStringArray::SafeDownCast(fd->GetAbstractArray(named("TopologyProblems").c_str())))
  {
    for (vtkIdType i = 0; i < text->GetNumberOfValues(); ++i)
    {
      problems.append(text->GetValue(i));
    }
  }
}

void Statistics::setHarmonicTimings(double laplacian, double factorization, double solves)
{
  Json::Value& detail = this->Root["harmonicSeconds"];
  detail["laplacian"] = laplacian;
  detail["factorization"] = factorization;
  detail["solves"] = solves;
}

void Statistics::setBaseTimings(double harmonic,
  double triangulation,
  double insertion,
  double layout)
{
  Json::Value& detail = this->Root["baseSeconds"];
  detail["harmonic"] = harmonic;
  detail["triangulation"] = triangulation;
  detail["insertion"] = insertion;
  detail["layout"] = layout;
}

void Statistics::setBaseTriangulation(vtkPolyData* triangulation, vtkPolyData* patches)
{
  vtkFieldData* fd = triangulation->GetFieldData();
  Json::Value& base = this->Root["base"];
  base["vertices"] = static_cast<Json::Int64>(triangulation->GetNumberOfPoints());
  base["edges"] = static_cast<Json::Int64>(triangulation->GetNumberOfLines());
  base["triangles"] = static_cast<Json::Int64>(triangulation->GetNumberOfPolys());
  base["eulerCharacteristic"] = intValue(fd, "EulerCharacteristic");
  base["insertedSites"] = intValue(fd, "InsertedSiteCount");
  base["rounds"] = intValue(fd, "Rounds");
  base["refinements"] = intValue(fd, "Refinements");
  base["flips"] = intValue(fd, "FlipCount");
  base["patchTriangles"] = static_cast<Json::Int64>(patches->GetNumberOfPolys());
  base["invertedPatchTriangles"] = intValue(patches->GetFieldData(), "InvertedTriangleCount");
}

void Statistics::setQuadMesh(vtkPolyData* quads)
{
  vtkFieldData* fd = quads->GetFieldData();
  Json::Value& q = this->Root["quads"];
  q["quads"] = static_cast<Json::Int64>(quads->GetNumberOfPolys());
  q["vertices"] = static_cast<Json::Int64>(quads->GetNumberOfPoints());
  q["matchedPairs"] = intValue(fd, "PairCount");
  q["unmatchedTriangles"] = intValue(fd, "SingularCount");
  q["mergedDoublets"] = intValue(fd, "MergedDoubletCount");
  q["rotatedDoublets"] = intValue(fd, "RotatedDoubletCount");
  q["extraordinaryVertices"] = intValue(fd, "ExtraordinaryVertexCount");
  if (fd->GetArray("CoarseToFineSplit"))
  {
    q["coarseToFineSplit"] = intValue(fd, "CoarseToFineSplit");
    q["collapsedFolds"] = intValue(fd, "CollapsedFolds");
    q["turnedEdges"] = intValue(fd, "TurnedEdges");
  }
}

void Statistics::setQuality(vtkPolyData* measured)
{
  vtkFieldData* fd = measured->GetFieldData();
  Json::Value& q = this->Root["quality"];
  for (const char* name : { "MinScaledJacobian",
         "MeanScaledJacobian",
         "MinCornerAngle",
         "MaxCornerAngle",
         "MaxEdgeRatio",
         "MaxBend",
         "MeanCornerDeviation",
         "P95CornerDeviation",
         "MaxCornerDeviation",
         "RelativeHausdorffDistance",
         "RelativeFeatureAlignmentError" })
  {
    if (vtkDataArray* a = fd->GetArray(name))
    {
      std::string key = name;
      key[0] = static_cast<char>(std::tolower(key[0]));
      q[key] = a->GetComponent(0, 0);
    }
  }
  for (const char* name : { "ScaledJacobianBelow03",
         "ScaledJacobianBelow0",
         "EdgeRatioAbove10",
         "FoldedOverQuads",
         "ExtraordinaryVertexCount",
         "IrregularBoundaryVertexCount" })
  {
    std::string key = name;
    key[0] = static_cast<char>(std::tolower(key[0]));
    q[key] = intValue(fd, name);
  }
  if (vtkDataArray* h = fd->GetArray("ValenceHistogram"))
  {
    Json::Value& histogram = q["valenceHistogram"];
    for (vtkIdType t = 0; t < h->GetNumberOfTuples(); ++t)
    {
      histogram[std::to_string(static_cast<int>(h->GetComponent(t, 0)))] =
        static_cast<int>(h->GetComponent(t, 1));
    }
  }
}

void Statistics::addStageTime(const std::string& stage, double seconds)
{
  this->Root["seconds"][stage] = seconds;
  this->Times.emplace_back(stage, seconds);
}

std::string Statistics::toJSON() const
{
  Json::StreamWriterBuilder writer;
  writer["indentation"] = "  ";
  return Json::writeString(writer, this->Root) + "\n";
}

std::string Statistics::summary() const
{
  std::ostringstream out;
  const Json::Value& input = this->Root["input"];
  out << "input: " << input["vertices"].asInt64() << " vertices, " << input["triangles"].asInt64()
      << " triangles, Euler characteristic " << input["eulerCharacteristic"].asInt64() << "\n";
  if (this->Root.isMember("decomposition"))
  {
    const Json::Value& d = this->Root["decomposition"];
    out << "features: " << this->Root["features"]["count"].asInt()
        << "; cells that are not disks: " << d["nonDiskCells"].size()
        << ", junctions: " << d["junctions"].asInt64()
        << " (not triangular: " << d["nonTriangularJunctions"].size()
        << "), repeated interfaces: " << d["repeatedInterfaces"].size() << " -> "
        << (d["closedBallProperty"].asBool() ? "dual is a triangulation"
                                             : "dual is not yet a triangulation")
        << "\n";
  }
  if (this->Root.isMember("base"))
  {
    const Json::Value& b = this->Root["base"];
    out << "base triangulation: " << b["vertices"].asInt64() << " vertices, "
        << b["edges"].asInt64() << " edges, " << b["triangles"].asInt64()
        << " triangles, Euler characteristic " << b["eulerCharacteristic"].asInt() << "; "
        << b["insertedSites"].asInt() << " sites inserted in " << b["rounds"].asInt() << " rounds";
    if (b["flips"].asInt() > 0)
    {
      out << ", " << b["flips"].asInt() << " edges flipped";
    }
    if (b["refinements"].asInt() > 0)
    {
      out << ", on the mesh split 1-to-4 " << b["refinements"].asInt() << " time(s)";
    }
    out << "; " << b["patchTriangles"].asInt64() << " triangles in the patches, "
        << b["invertedPatchTriangles"].asInt() << " inverted\n";
  }
  if (this->Root.isMember("quads"))
  {
    const Json::Value& q = this->Root["quads"];
    out << "quad mesh: " << q["quads"].asInt64() << " quads, " << q["vertices"].asInt64()
        << " vertices, " << q["extraordinaryVertices"].asInt() << " extraordinary; "
        << q["matchedPairs"].asInt() << " paired and " << q["unmatchedTriangles"].asInt()
        << " unpaired triangles of T, " << q["mergedDoublets"].asInt() << " doublets merged and "
        << q["rotatedDoublets"].asInt() << " rotated\n";
  }
  if (this->Root.isMember("quality"))
  {
    const Json::Value& q = this->Root["quality"];
    out << "quality: corners " << q["meanCornerDeviation"].asDouble()
        << " degrees from square on average (95 % within " << q["p95CornerDeviation"].asDouble()
        << "), scaled Jacobian min " << q["minScaledJacobian"].asDouble() << " ("
        << q["scaledJacobianBelow0"].asInt() << " quads below 0), " << q["edgeRatioAbove10"].asInt()
        << " quads longer than 10 times their width, " << q["foldedOverQuads"].asInt()
        << " folded over a ridge, Hausdorff " << 100.0 * q["relativeHausdorffDistance"].asDouble()
        << " % of the diagonal\n";
  }
  out << "time:";
  for (const auto& [stage, seconds] : this->Times)
  {
    out << ' ' << stage << ' ' << std::fixed << std::setprecision(3) << seconds << " s";
  }
  out << "\n";
  return out.str();
}

} // namespace tqmesh
