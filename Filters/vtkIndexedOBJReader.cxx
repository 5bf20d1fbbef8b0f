#include "vtkIndexedOBJReader.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <istream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkIndexedOBJReader);

bool vtkIndexedOBJReader::ReadMesh(std::istream& file, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::vector<std::vector<long long>> faces;
  std::string line, keyword, corner;
  for (int number = 1; std::getline(file, line); ++number)
  {
    std::istringstream in(line);
    if (!(in >> keyword))
    {
      continue;
    }
    if (keyword == "v")
    {
      double p[3];
      if (!(in >> p[0] >> p[1] >> p[2]))
      {
        vtkErrorMacro(<< this->FileName << ", line " << number << ": bad vertex coordinates");
        return false;
      }
      points->InsertNextPoint(p);
    }
    else if (keyword == "f")
    {
      std::vector<long long> face;
      while (in >> corner)
      {
        // "a", "a/b", "a//c" or "a/b/c": the position index is the first number.
        std::istringstream index(corner.substr(0, corner.find('/')));
        long long id = 0;
        if (!(index >> id) || id == 0)
        {
          vtkErrorMacro(<< this->FileName << ", line " << number << ": bad face corner '" << corner
                        << "'");
          return false;
        }
        // Negative indices count back from the vertices read so far.
        face.push_back(id > 0 ? id - 1 : points->GetNumberOfPoints() + id);
      }
      if (face.size() < 3)
      {
        vtkErrorMacro(<< this->FileName << ", line " << number
                      << ": a face needs at least 3 corners");
        return false;
      }
      faces.push_back(std::move(face));
    }
  }
  // Resolve indices once all vertices are known (a face may precede the vertices it uses).
  const long long nv = points->GetNumberOfPoints();
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> ids;
  for (size_t f = 0; f < faces.size(); ++f)
  {
    ids.clear();
    for (long long id : faces[f])
    {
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
