#include "vtkPLYMeshReader.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cstdint>
#include <cstring>
#include <istream>
#include <map>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPLYMeshReader);

namespace
{
enum class Format
{
  Ascii,
  Little,
  Big,
};

struct Property
{
  std::string Name;
  std::string Type;      ///< value type, or the item type of a list
  std::string CountType; ///< the count type of a list; empty for a scalar
};

struct Element
{
  std::string Name;
  unsigned long long Count = 0;
  std::vector<Property> Properties;
};

int sizeOf(const std::string& type)
{
  static const std::map<std::string, int> sizes = { { "char", 1 },
    { "uchar", 1 },
    { "int8", 1 },
    { "uint8", 1 },
    { "short", 2 },
    { "ushort", 2 },
    { "int16", 2 },
    { "uint16", 2 },
    { "int", 4 },
    { "uint", 4 },
    { "int32", 4 },
    { "uint32", 4 },
    { "float", 4 },
    { "float32", 4 },
    { "double", 8 },
    { "float64", 8 } };
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

/// Reads one value of a PLY type as double; false at the end of the data or on a bad token.
bool readValue(std::istream& in, Format format, const std::string& type, double& value)
{
  if (format == Format::Ascii)
  {
    return static_cast<bool>(in >> value);
  }
  const int size = sizeOf(type);
  unsigned char bytes[8];
  if (!in.read(reinterpret_cast<char*>(bytes), size))
  {
    return false;
  }
  const bool little = format == Format::Little;
  unsigned char ordered[8];
  for (int k = 0; k < size; ++k)
  {
    ordered[k] = little ? bytes[k] : bytes[size - 1 - k]; // to little-endian (the machine's order)
  }
  const bool isSigned = type == "char" || type == "int8" || type == "short" || type == "int16" ||
    type == "int" || type == "int32";
  if (type == "float" || type == "float32")
  {
    float f;
    std::memcpy(&f, ordered, 4);
    value = f;
  }
  else if (type == "double" || type == "float64")
  {
    std::memcpy(&value, ordered, 8);
  }
  else
  {
    std::uint64_t u = 0;
    for (int k = size - 1; k >= 0; --k)
    {
      u = (u << 8) | ordered[k];
    }
    if (isSigned && size < 8 && (u >> (8 * size - 1)) & 1u)
    {
      value = static_cast<double>(static_cast<std::int64_t>(u) - (std::int64_t(1) << (8 * size)));
    }
    else
    {
      value = static_cast<double>(u);
    }
  }
  return true;
}
} // namespace

bool vtkPLYMeshReader::ReadMesh(std::istream& file, vtkPolyData* output)
{
  // Header.
  std::string line;
  if (!std::getline(file, line) || line.compare(0, 3, "ply") != 0)
  {
    vtkErrorMacro(<< this->FileName << ": not a PLY file");
    return false;
  }
  const std::streampos start = file.tellg();
  file.seekg(0, std::ios::end);
  const unsigned long long fileSize = static_cast<unsigned long long>(file.tellg());
  file.seekg(start);
  Format format = Format::Ascii;
  std::vector<Element> elements;
  while (std::getline(file, line))
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format")
    {
      std::string name;
      words >> name;
      format = name == "ascii" ? Format::Ascii
                               : (name == "binary_big_endian" ? Format::Big : Format::Little);
      if (name != "ascii" && name != "binary_little_endian" && name != "binary_big_endian")
      {
        vtkErrorMacro(<< this->FileName << ": unknown PLY format '" << name << "'");
        return false;
      }
    }
    else if (keyword == "element")
    {
      Element e;
      words >> e.Name >> e.Count;
      if (!words || e.Count > fileSize)
      {
        vtkErrorMacro(<< this->FileName << ": element '" << e.Name << "' has a bad count");
        return false;
      }
      elements.push_back(e);
    }
    else if (keyword == "property" && !elements.empty())
    {
      Property p;
      std::string type;
      words >> type;
      if (type == "list")
      {
        words >> p.CountType >> p.Type;
      }
      else
      {
        p.Type = type;
      }
      words >> p.Name;
      if (!words || sizeOf(p.Type) == 0 || (!p.CountType.empty() && sizeOf(p.CountType) == 0))
      {
        vtkErrorMacro(<< this->FileName << ": bad property line '" << line << "'");
        return false;
      }
      elements.back().Properties.push_back(p);
    }
    else if (keyword == "end_header")
    {
      break;
    }
  }

  // Body: vertices and faces kept, everything else read past.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> corners;
  for (const Element& e : elements)
  {
    for (unsigned long long i = 0; i < e.Count; ++i)
    {
      double xyz[3] = { 0.0, 0.0, 0.0 };
      corners.clear();
      for (const Property& p : e.Properties)
      {
        double value = 0.0;
        if (!readValue(file, format, p.CountType.empty() ? p.Type : p.CountType, value))
        {
          vtkErrorMacro(<< this->FileName << ": " << e.Name << " " << i << " ends early");
          return false;
        }
        if (p.CountType.empty())
        {
          const int axis = p.Name == "x" ? 0 : (p.Name == "y" ? 1 : (p.Name == "z" ? 2 : -1));
          if (e.Name == "vertex" && axis >= 0)
          {
            xyz[axis] = value;
          }
          continue;
        }
        const bool indices =
          e.Name == "face" && (p.Name == "vertex_indices" || p.Name == "vertex_index");
        if (value < 0 || value > 1e6)
        {
          vtkErrorMacro(<< this->FileName << ": " << e.Name << " " << i << " has a bad list size");
          return false;
        }
        for (long long k = 0; k < static_cast<long long>(value); ++k)
        {
          double item = 0.0;
          if (!readValue(file, format, p.Type, item))
          {
            vtkErrorMacro(<< this->FileName << ": " << e.Name << " " << i << " ends early");
            return false;
          }
          if (indices)
          {
            corners.push_back(static_cast<vtkIdType>(item));
            if (item < 0 || item != static_cast<double>(corners.back()))
            {
              vtkErrorMacro(<< this->FileName << ": face " << i << " has a bad vertex index");
              return false;
            }
          }
        }
      }
      if (e.Name == "vertex")
      {
        points->InsertNextPoint(xyz);
      }
      else if (e.Name == "face")
      {
        for (vtkIdType c : corners)
        {
          if (c >= points->GetNumberOfPoints())
          {
            vtkErrorMacro(<< this->FileName << ": face " << i << " refers to vertex " << c
                          << ", but the file has " << points->GetNumberOfPoints() << " vertices");
            return false;
          }
        }
        if (corners.size() >= 3)
        {
          polys->InsertNextCell(static_cast<vtkIdType>(corners.size()), corners.data());
        }
      }
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return true;
}
