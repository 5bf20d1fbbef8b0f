#include "vtkOFFReader.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "TextTokens.h"

#include <algorithm>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkOFFReader);

namespace
{
/// Yields the whitespace-separated tokens of a file, skipping '#' comments, and knows the line
/// number.
class OFFTokenizer
{
public:
  explicit OFFTokenizer(std::istream& in)
    : In(in)
  {
  }
  bool next(std::string_view& token)
  {
    while (!tqm::nextToken(this->Text, this->Position, token))
    {
      if (!std::getline(this->In, this->Text))
      {
        return false;
      }
      ++this->LineNumber;
      this->Text.erase(std::min(this->Text.find('#'), this->Text.size()));
      this->Position = 0;
    }
    return true;
  }
  bool next(std::string& token)
  {
    std::string_view view;
    if (!this->next(view))
    {
      return false;
    }
    token = view;
    return true;
  }
  /// The next token as a number (tqm::parseNumber).
  template<typename T>
  bool next(T& value)
  {
    std::string_view token;
    return this->next(token) && tqm::parseNumber(token, value);
  }
  /// Drops the rest of the current line (per-element colours).
  void skipLine() { this->Position = this->Text.size(); }
  int lineNumber() const { return this->LineNumber; }

private:
  std::istream& In;
  std::string Text; ///< the current line, comment removed
  size_t Position = 0;
  int LineNumber = 0;
};
} // namespace

bool vtkOFFReader::ReadMesh(std::istream& file, vtkPolyData* output)
{
  OFFTokenizer tokens(file);
  std::string header;
  if (!tokens.next(header) || header.size() < 3 || header.compare(header.size() - 3, 3, "OFF") != 0)
  {
    vtkErrorMacro(<< this->FileName << ": not an OFF file (no OFF header)");
    return false;
  }
  // Variants (C colour, N normal, ST texture) add values after a vertex's coordinates: 3 or 4 for a
  // colour, so the rest of such a vertex's line is dropped rather than counted.
  const std::string prefix = header.substr(0, header.size() - 3);
  const bool extras = prefix.find_first_of("CNS") != std::string::npos;
  long long nv = 0, nf = 0, ne = 0;
  if (!tokens.next(nv) || !tokens.next(nf) || !tokens.next(ne) || nv < 0 || nf < 0)
  {
    vtkErrorMacro(<< this->FileName << ", line " << tokens.lineNumber()
                  << ": bad vertex/face counts");
    return false;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (long long i = 0; i < nv; ++i)
  {
    double p[3];
    if (!tokens.next(p[0]) || !tokens.next(p[1]) || !tokens.next(p[2]))
    {
      vtkErrorMacro(<< this->FileName << ", line " << tokens.lineNumber()
                    << ": bad coordinates of vertex " << i);
      return false;
    }
    if (extras)
    {
      tokens.skipLine();
    }
    points->InsertNextPoint(p); // not preallocated: the header's counts are not trusted
  }
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < nf; ++f)
  {
    long long n = 0;
    if (!tokens.next(n) || n < 3 || n > nv) // (more corners than vertices would repeat some)
    {
      vtkErrorMacro(<< this->FileName << ", line " << tokens.lineNumber()
                    << ": bad corner count of face " << f);
      return false;
    }
    ids.resize(n);
    for (long long k = 0; k < n; ++k)
    {
      long long id = -1;
      if (!tokens.next(id) || id < 0 || id >= nv)
      {
        vtkErrorMacro(<< this->FileName << ", line " << tokens.lineNumber() << ": face " << f
                      << " has a bad vertex index");
        return false;
      }
      ids[k] = static_cast<vtkIdType>(id);
    }
    tokens.skipLine();
    polys->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return true;
}
