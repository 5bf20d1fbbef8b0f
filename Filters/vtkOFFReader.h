/**
 * @class vtkOFFReader
 * @brief Reads Object File Format (.off) polygon meshes into vtkPolyData.
 *
 * Accepts the ASCII "OFF" header (optionally "COFF"/"NOFF"/"STOFF" variants, whose extra values
 * after each vertex's coordinates, up to the end of its line, are skipped: colours of 3 or 4
 * values alike), '#' comments, and faces of three or more corners (written as polygons). Vertex
 * colours and face colours are ignored. A malformed file gives an error naming the line and an
 * empty output.
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "TemplateQuadMeshingFiltersModule.h"
#include "vtkMeshTextReader.h"

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkOFFReader : public vtkMeshTextReader
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkMeshTextReader);

protected:
  vtkOFFReader() = default;
  ~vtkOFFReader() override = default;
  bool ReadMesh(std::istream& file, vtkPolyData* output) override;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
