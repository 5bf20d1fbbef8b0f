/**
 * @class vtkIndexedOBJReader
 * @brief Reads the vertices and faces of a Wavefront OBJ file, keeping the file's vertex numbering.
 *
 * vtkOBJReader duplicates a vertex wherever its normal or texture coordinate differs between faces,
 * so vertex ids in feature files (which count the file's "v" lines) would no longer match, and the
 * surface would fall apart into pieces. This reader keeps point i = the i-th "v" line and ignores
 * normals, texture coordinates, groups and materials. Faces may have any number of corners ("f
 * a/b/c ..."; negative indices count back from the vertices read so far). A malformed line gives an
 * error naming it and an empty output.
 */
#ifndef vtkIndexedOBJReader_h
#define vtkIndexedOBJReader_h

#include "TemplateQuadMeshingFiltersModule.h"
#include "vtkMeshTextReader.h"

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkIndexedOBJReader : public vtkMeshTextReader
{
public:
  static vtkIndexedOBJReader* New();
  vtkTypeMacro(vtkIndexedOBJReader, vtkMeshTextReader);

protected:
  vtkIndexedOBJReader() = default;
  ~vtkIndexedOBJReader() override = default;
  bool ReadMesh(std::istream& file, vtkPolyData* output) override;

private:
  vtkIndexedOBJReader(const vtkIndexedOBJReader&) = delete;
  void operator=(const vtkIndexedOBJReader&) = delete;
};

#endif
