#include "vtkPLYMeshReader.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "TextTokens.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <string>
#include <string_view>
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

struct ScalarType
{
  int Size = 0; ///< bytes in a binary body; 0: not a PLY type
  bool Signed = false;
  bool Float = false;
};

/// The PLY type of that name (both the original names and the sized ones); Size 0 when unknown.
ScalarType scalarType(std::string_view name)
{
  struct Named
  {
    std::string_view Name;
    ScalarType Type;
  };
  static constexpr Named types[] = { { "char", { 1, true, false } },
    { "uchar", { 1, false, false } },
    { "int8", { 1, true, false } },
    { "uint8", { 1, false, false } },
    { "short", { 2, true, false } },
    { "ushort", { 2, false, false } },
    { "int16", { 2, true, false } },
    { "uint16", { 2, false, false } },
    { "int", { 4, true, false } },
    { "uint", { 4, false, false } },
    { "int32", { 4, true, false } },
    { "uint32", { 4, false, false } },
    { "float", { 4, true, true } },
    { "float32", { 4, true, true } },
    { "double", { 8, true, true } },
    { "float64", { 8, true, true } } };
  for (const Named& t : types)
  {
    if (t.Name == name)
    {
      return t.Type;
    }
  }
  return ScalarType();
}

/// What a property is to this reader.
enum class Role
{
  Skipped,
  X,
  Y,
  Z,
  Indices,
};

struct Property
{
  std::string Name;
  ScalarType Type;  ///< value type, or the item type of a list
  ScalarType Count; ///< the count type of a list; Size 0 for a scalar
  Role Use = Role::Skipped;
  bool isList() const { return this->Count.Size > 0; }
};

struct Element
{
  std::string Name;
  unsigned long long Count = 0;
  std::vector<Property> Properties;
};

/// The values of the body, one at a time, from memory: tokens of the ASCII text (across lines), or
/// binary values of either byte order.
class BodyReader
{
public:
  BodyReader(std::string_view body, Format format)
    : Body(body)
    , Encoding(format)
  {
  }

  /// The next value as a double; false at the end of the body or on an ASCII token that is no
  /// finite number (as the OFF and OBJ readers; a binary value may be any double).
  bool next(const ScalarType& type, double& value)
  {
    if (this->Encoding == Format::Ascii)
    {
      std::string_view token;
      if (!tqm::nextToken(this->Body, this->Position, token))
      {
        return false;
      }
      this->Malformed = !tqm::parseNumber(token, value);
      return !this->Malformed;
    }
    if (this->Body.size() - this->Position < static_cast<size_t>(type.Size))
    {
      this->Position = this->Body.size();
      return false;
    }
    const auto* bytes = reinterpret_cast<const unsigned char*>(this->Body.data() + this->Position);
    this->Position += type.Size;
    const bool little = this->Encoding == Format::Little;
    std::uint64_t bits = 0; // most significant byte first
    for (int k = 0; k < type.Size; ++k)
    {
      bits = (bits << 8) | bytes[little ? type.Size - 1 - k : k];
    }
    if (type.Float && type.Size == 4)
    {
      const auto narrow = static_cast<std::uint32_t>(bits);
      float f;
      std::memcpy(&f, &narrow, 4);
      value = f;
    }
    else if (type.Float)
    {
      std::memcpy(&value, &bits, 8);
    }
    else if (type.Signed && type.Size < 8 && ((bits >> (8 * type.Size - 1)) & 1u))
    {
      value =
        static_cast<double>(static_cast<std::int64_t>(bits) - (std::int64_t(1) << (8 * type.Size)));
    }
    else
    {
      value = static_cast<double>(bits);
    }
    return true; // not-a-number and infinities too: the caller checks the values it keeps
  }

  /// Why next() failed: an ASCII token that is no finite number (else the body ended).
  bool malformed() const { return this->Malformed; }

private:
  std::string_view Body;
  Format Encoding;
  size_t Position = 0;
  bool Malformed = false;
};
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
  bool ended = false;
  while (!ended && std::getline(file, line))
  {
    size_t position = 0;
    std::string_view word;
    const auto next = [&]() { return tqm::nextToken(line, position, word); };
    if (!next())
    {
      continue;
    }
    if (word == "format")
    {
      word = next() ? word : std::string_view();
      format = word == "ascii" ? Format::Ascii
                               : (word == "binary_big_endian" ? Format::Big : Format::Little);
      if (word != "ascii" && word != "binary_little_endian" && word != "binary_big_endian")
      {
        vtkErrorMacro(<< this->FileName << ": unknown PLY format '" << std::string(word) << "'");
        return false;
      }
    }
    else if (word == "element")
    {
      Element e;
      const bool named = next();
      e.Name = named ? std::string(word) : std::string();
      if (!named || !next() || !tqm::parseNumber(word, e.Count) || e.Count > fileSize)
      {
        vtkErrorMacro(<< this->FileName << ": element '" << e.Name << "' has a bad count");
        return false;
      }
      elements.push_back(e);
    }
    else if (word == "property" && elements.empty())
    {
      vtkErrorMacro(<< this->FileName << ": property line before any element: '" << line << "'");
      return false;
    }
    else if (word == "property")
    {
      Property p;
      bool good = next();
      if (good && word == "list")
      {
        good = next();
        p.Count = scalarType(word);
        good = good && p.Count.Size > 0 && !p.Count.Float && next();
      }
      p.Type = scalarType(word);
      good = good && p.Type.Size > 0 && next();
      if (!good)
      {
        vtkErrorMacro(<< this->FileName << ": bad property line '" << line << "'");
        return false;
      }
      p.Name = word;
      const std::string& element = elements.back().Name;
      if (element == "vertex" && !p.isList())
      {
        p.Use =
          p.Name == "x" ? Role::X : (p.Name == "y" ? Role::Y : (p.Name == "z" ? Role::Z : p.Use));
      }
      else if (element == "face" && p.isList() &&
        (p.Name == "vertex_indices" || p.Name == "vertex_index"))
      {
        p.Use = Role::Indices;
      }
      elements.back().Properties.push_back(p);
    }
    else if (word == "end_header")
    {
      ended = true;
    }
  }

  const std::streampos bodyStart = file.tellg();
  if (!ended || bodyStart < 0)
  {
    vtkErrorMacro(<< this->FileName << ": the PLY header has no end_header line");
    return false;
  }

  // Body, read at once: vertices and faces kept, everything else read past.
  std::string text(fileSize - std::min<unsigned long long>(fileSize, bodyStart), '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(file.gcount()));
  BodyReader values(text, format);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> corners;
  for (const Element& e : elements)
  {
    const auto failure = [&](unsigned long long i)
    {
      if (values.malformed())
      {
        vtkErrorMacro(<< this->FileName << ": " << e.Name << " " << i
                      << " has a value that is not a finite number");
      }
      else
      {
        vtkErrorMacro(<< this->FileName << ": " << e.Name << " " << i << " ends early");
      }
      return false;
    };
    const bool vertices = e.Name == "vertex", faces = e.Name == "face";
    for (unsigned long long i = 0; i < e.Count; ++i)
    {
      double xyz[3] = { 0.0, 0.0, 0.0 };
      corners.clear();
      for (const Property& p : e.Properties)
      {
        double value = 0.0;
        if (!values.next(p.isList() ? p.Count : p.Type, value))
        {
          return failure(i);
        }
        if (!p.isList())
        {
          if (p.Use != Role::Skipped)
          {
            if (!std::isfinite(value))
            {
              vtkErrorMacro(<< this->FileName << ": " << e.Name << " " << i
                            << " has a coordinate that is not a finite number");
              return false;
            }
            xyz[static_cast<int>(p.Use) - static_cast<int>(Role::X)] = value; // X, Y, Z in order
          }
          continue;
        }
        if (!(value >= 0 && value <= 1e6) || value != std::floor(value))
        {
          vtkErrorMacro(<< this->FileName << ": " << e.Name << " " << i << " has a bad list size");
          return false;
        }
        for (long long k = 0; k < static_cast<long long>(value); ++k)
        {
          double item = 0.0;
          if (!values.next(p.Type, item))
          {
            return failure(i);
          }
          if (p.Use == Role::Indices)
          {
            // Checked before the cast: not a number, negative, fractional or too large.
            if (!(item >= 0 && item < 9.0e18) || item != std::floor(item))
            {
              vtkErrorMacro(<< this->FileName << ": face " << i << " has a bad vertex index");
              return false;
            }
            corners.push_back(static_cast<vtkIdType>(item));
          }
        }
      }
      if (vertices)
      {
        points->InsertNextPoint(xyz);
      }
      else if (faces)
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
        if (corners.size() < 3) // as the OFF reader: a face has three corners or more
        {
          vtkErrorMacro(<< this->FileName << ": face " << i << " has " << corners.size()
                        << " corners (a face needs three or more)");
          return false;
        }
        polys->InsertNextCell(static_cast<vtkIdType>(corners.size()), corners.data());
      }
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return true;
}
