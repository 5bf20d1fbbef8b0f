#include "vtkFeatureJSONReader.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtk_jsoncpp.h>

#include <cmath>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkFeatureJSONReader);

namespace
{
/// Appends one feature point (an id or [x, y, z]) to the output, or explains why it cannot.
class FeaturePointBuilder
{
public:
  FeaturePointBuilder(vtkPolyData* mesh, bool requireMesh)
    : Mesh(mesh)
    , RequireMesh(requireMesh)
  {
    this->Points->SetDataTypeToDouble();
    this->Ids->SetName("MeshVertexId");
  }

  bool add(const Json::Value& value, const std::string& where, vtkIdType& point, std::string& error)
  {
    double p[3] = { 0.0, 0.0, 0.0 };
    vtkIdType id = -1;
    if (value.isIntegral())
    {
      if (!value.isInt64())
      {
        error = where + ": the vertex id is too large";
        return false;
      }
      id = static_cast<vtkIdType>(value.asInt64());
      const vtkIdType count = this->Mesh ? this->Mesh->GetNumberOfPoints() : 0;
      if (!this->Mesh && this->RequireMesh)
      {
        error = where + ": a vertex id needs the mesh (connect it to the reader's input)";
        return false;
      }
      if (id < 0 || (this->Mesh && id >= count))
      {
        std::ostringstream msg;
        msg << where << ": vertex id " << id << " is out of range (the mesh has " << count
            << " vertices)";
        error = msg.str();
        return false;
      }
      if (this->Mesh)
      {
        this->Mesh->GetPoint(id, p);
      }
      else
      {
        ++this->Unplaced; // stays at the origin; MeshVertexId says where it belongs
      }
    }
    else if (value.isArray() && value.size() == 3 && value[0].isNumeric() && value[1].isNumeric() &&
      value[2].isNumeric())
    {
      for (Json::ArrayIndex k = 0; k < 3; ++k)
      {
        p[k] = value[k].asDouble();
      }
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      {
        error = where + ": the position is not finite";
        return false;
      }
    }
    else
    {
      error = where + ": expected a vertex id or [x, y, z]";
      return false;
    }
    point = this->Points->InsertNextPoint(p);
    this->Ids->InsertNextValue(id);
    return true;
  }

  vtkPolyData* Mesh;
  bool RequireMesh;
  vtkIdType Unplaced = 0;
  vtkNew<vtkPoints> Points;
  vtkNew<vtkIdTypeArray> Ids;
};
} // namespace

vtkFeatureJSONReader::vtkFeatureJSONReader()
{
  this->SetNumberOfInputPorts(1);
}

int vtkFeatureJSONReader::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkFeatureJSONReader::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize(); // filled only at the end: a failure leaves it empty
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0]);
  std::ifstream file(this->FileName);
  if (!file)
  {
    vtkErrorMacro(<< "cannot open " << this->FileName);
    return 0;
  }
  Json::Value root;
  Json::CharReaderBuilder builder;
  std::string parseErrors;
  bool parsed = false;
  try
  {
    parsed = Json::parseFromStream(builder, file, &root, &parseErrors);
  }
  catch (const std::exception& e) // jsoncpp throws on pathological input (e.g. very deep nesting)
  {
    parseErrors = e.what();
  }
  if (!parsed)
  {
    // jsoncpp says "* Line 1, Column 20\n  Syntax error: ...\n": the place and its reason.
    std::istringstream lines(parseErrors);
    std::string line, reason;
    for (int k = 0; k < 2 && std::getline(lines, line); ++k)
    {
      const size_t start = line.find_first_not_of("* ");
      if (start != std::string::npos)
      {
        reason += (reason.empty() ? "" : ": ") + line.substr(start);
      }
    }
    vtkErrorMacro(<< this->FileName << ": not valid JSON: " << reason);
    return 0;
  }
  if (!root.isObject())
  {
    vtkErrorMacro(<< this->FileName << ": expected an object with \"sites\" and \"curves\"");
    return 0;
  }
  for (const std::string& key : root.getMemberNames())
  {
    if (key != "sites" && key != "curves")
    {
      vtkErrorMacro(<< this->FileName << ": unknown key \"" << key
                    << "\" (expected \"sites\", \"curves\")");
      return 0;
    }
  }
  const Json::Value& sites = root["sites"];
  const Json::Value& curves = root["curves"];
  if ((!sites.isNull() && !sites.isArray()) || (!curves.isNull() && !curves.isArray()))
  {
    vtkErrorMacro(<< this->FileName << ": \"sites\" and \"curves\" must be arrays");
    return 0;
  }

  FeaturePointBuilder builderOfPoints(mesh, this->RequireMesh);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkCellArray> lines;
  std::string error;
  for (Json::ArrayIndex s = 0; s < sites.size(); ++s)
  {
    vtkIdType point;
    if (!builderOfPoints.add(sites[s], "sites[" + std::to_string(s) + "]", point, error))
    {
      vtkErrorMacro(<< this->FileName << ": " << error);
      return 0;
    }
    verts->InsertNextCell(1, &point);
  }
  for (Json::ArrayIndex c = 0; c < curves.size(); ++c)
  {
    const std::string where = "curves[" + std::to_string(c) + "]";
    if (!curves[c].isArray() || curves[c].size() < 2)
    {
      vtkErrorMacro(<< this->FileName << ": " << where
                    << ": expected an array of at least 2 points");
      return 0;
    }
    std::vector<vtkIdType> ids(curves[c].size());
    for (Json::ArrayIndex k = 0; k < curves[c].size(); ++k)
    {
      if (!builderOfPoints.add(curves[c][k], where + "[" + std::to_string(k) + "]", ids[k], error))
      {
        vtkErrorMacro(<< this->FileName << ": " << error);
        return 0;
      }
    }
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  output->SetPoints(builderOfPoints.Points);
  output->SetVerts(verts);
  output->SetLines(lines);
  output->GetPointData()->AddArray(builderOfPoints.Ids);
  if (builderOfPoints.Unplaced > 0)
  {
    vtkWarningMacro(<< this->FileName << ": " << builderOfPoints.Unplaced
                    << " vertex ids without a mesh: their points are at the origin (the meshing "
                       "filters place them by MeshVertexId)");
  }
  return 1;
}

void vtkFeatureJSONReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "RequireMesh: " << (this->RequireMesh ? "On" : "Off") << "\n";
}
