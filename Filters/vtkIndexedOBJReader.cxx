#include "vtkIndexedOBJReader.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "TextTokens.h"

#include <istream>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkIndexedOBJReader);

bool vtkIndexedOBJReader::ReadMesh(std::istream& file, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  // The faces' corners one after the other, and where each face starts (one array, not one per
  // face).
  std::vector<long long> corners;
  std::vector<std::size_t> faceStart{ 0 };
  std::string line;
  for (int number = 1; std::getline(file, line); ++number)
  {
    std::size_t position = 0;
    std::string_view keyword;
    if (!tqm::nextToken(line, position, keyword))
    {
      continue;
    }
    if (keyword == "v")
    {
      double p[3];
      std::string_view token;
      for (double& x : p)
      {
        if (!tqm::nextToken(line, position, token) || !tqm::parseNumber(token, x))
        {
          vtkErrorMacro(<< this->FileName << ", line " << number << ": bad vertex coordinates");
          return false;
        }
      }
      points->InsertNextPoint(p); // what follows (a colour, a weight) is not read
    }
    else if (keyword == "f")
    {
      std::string_view corner;
      while (tqm::nextToken(line, position, corner))
      {
        // "a", "a/b", "a//c" or "a/b/c": the position index is the first number.
        long long id = 0;
        if (!tqm::parseNumber(corner.substr(0, corner.find('/')), id) || id == 0)
        {
          vtkErrorMacro(<< this->FileName << ", line " << number << ": bad face corner '"
                        << std::string(corner) << "'");
          return false;
        }
        // Negative indices count back from the vertices read so far.
        corners.push_back(id > 0 ? id - 1 : points->GetNumberOfPoints() + id);
      }
      if (corners.size() - faceStart.back() < 3)
      {
        vtkErrorMacro(<< this->FileName << ", line " << number
                      << ": a face needs at least 3 corners");
        return false;
      }
      faceStart.push_back(corners.size());
    }
  }
  // Resolve indices once all vertices are known (a face may precede the vertices it uses).
  const long long nv = points->GetNumberOfPoints();
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> ids;
  for (size_t f = 0; f + 1 < faceStart.size(); ++f)
  {
    ids.clear();
    for (size_t k = faceStart[f]; k < faceStart[f + 1]; ++k)
    {
      const long long id = corners[k];
      if (id < 0 || id >= nv)
      {
        vtkErrorMacro(<< this->FileName << ": face " << f << " refers to vertex " << id + 1
                      << ", but the file has " << nv << " vertices");
        return false;
      }
      ids.push_back(static_cast<vtkIdType>(id));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return true;
}
